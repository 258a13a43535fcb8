#pragma once
// Opening a TIFF with libtiff's messages collected per file instead of printed to stderr
// (internal to io/tiff_*.cpp).
#include <tiffio.h>

#include <filesystem>
#include <memory>
#include <string>

namespace filosim::tiff_detail {

struct TiffMessages {
  std::string errors;
  std::string warnings;
};

struct TiffCloser {
  void operator()(TIFF* t) const { TIFFClose(t); }
};
using TiffHandle = std::unique_ptr<TIFF, TiffCloser>;

/// TIFFOpen with `mode` ("r", or "w" for classic TIFF); messages go to `messages`, which must
/// outlive the handle.
TiffHandle open_tiff(const std::filesystem::path& path, const char* mode, TiffMessages& messages);

}  // namespace filosim::tiff_detail
