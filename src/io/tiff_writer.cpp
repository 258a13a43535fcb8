// Writing 3D TIFF stacks.
#include "io/tiff.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>
#include <type_traits>

#include "io/atomic_file.h"
#include "io/tiff_handle.h"

namespace filosim {
namespace {

using tiff_detail::open_tiff;
using tiff_detail::TiffHandle;
using tiff_detail::TiffMessages;

// Shortest text that reads back as the same double.
std::string shortest(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

std::string imagej_description(const TiffStackInfo& info) {
  const std::string z = std::to_string(info.dims.z());
  std::string d = "ImageJ=1.11a\nimages=" + z + "\nslices=" + z +
                  "\nunit=um\nspacing=" + shortest(info.voxel_size_um.z()) + "\n";
  if (info.frame_interval_s) d += "finterval=" + shortest(*info.frame_interval_s) + "\n";
  return d + "loop=false\n";
}

template <class T>
constexpr int sample_format() {
  return std::is_floating_point_v<T> ? SAMPLEFORMAT_IEEEFP : SAMPLEFORMAT_UINT;
}

template <class T>
void write_stack(const std::filesystem::path& path, std::span<const T> values,
                 const TiffStackInfo& info) {
  if (!(info.dims.minCoeff() > 0)) throw std::invalid_argument("write_tiff_stack: empty stack");
  const std::size_t page = static_cast<std::size_t>(info.dims.x()) * info.dims.y();
  if (values.size() != page * static_cast<std::size_t>(info.dims.z())) {
    throw std::invalid_argument("write_tiff_stack: value count differs from dims");
  }
  if (!(info.voxel_size_um.minCoeff() > 0.0)) {
    throw std::invalid_argument("write_tiff_stack: voxel size must be > 0");
  }
  AtomicFile file(path);
  TiffMessages messages;
  {
    TiffHandle tif = open_tiff(file.temp_path(), "w", messages);  // "w": classic TIFF
    if (!tif) throw std::runtime_error("cannot create " + path.string() + ": " + messages.errors);
    const std::string description = imagej_description(info);
    for (int k = 0; k < info.dims.z(); ++k) {
      TIFF* t = tif.get();
      TIFFSetField(t, TIFFTAG_SUBFILETYPE, 0);
      TIFFSetField(t, TIFFTAG_IMAGEWIDTH, static_cast<std::uint32_t>(info.dims.x()));
      TIFFSetField(t, TIFFTAG_IMAGELENGTH, static_cast<std::uint32_t>(info.dims.y()));
      TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, static_cast<std::uint16_t>(8 * sizeof(T)));
      TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, static_cast<std::uint16_t>(1));
      TIFFSetField(t, TIFFTAG_SAMPLEFORMAT, static_cast<std::uint16_t>(sample_format<T>()));
      TIFFSetField(t, TIFFTAG_PHOTOMETRIC, static_cast<std::uint16_t>(PHOTOMETRIC_MINISBLACK));
      TIFFSetField(t, TIFFTAG_PLANARCONFIG, static_cast<std::uint16_t>(PLANARCONFIG_CONTIG));
      TIFFSetField(t, TIFFTAG_COMPRESSION, static_cast<std::uint16_t>(COMPRESSION_NONE));
      TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, static_cast<std::uint32_t>(info.dims.y()));
      TIFFSetField(t, TIFFTAG_XRESOLUTION, 1.0 / info.voxel_size_um.x());
      TIFFSetField(t, TIFFTAG_YRESOLUTION, 1.0 / info.voxel_size_um.y());
      TIFFSetField(t, TIFFTAG_RESOLUTIONUNIT, static_cast<std::uint16_t>(RESUNIT_NONE));
      if (k == 0) TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, description.c_str());
      // libtiff's write API takes a non-const buffer but does not modify it without compression.
      void* data = const_cast<T*>(values.data() + page * static_cast<std::size_t>(k));
      const tmsize_t bytes = static_cast<tmsize_t>(page * sizeof(T));
      errno = 0;
      if (TIFFWriteEncodedStrip(t, 0, data, bytes) != bytes || !TIFFWriteDirectory(t)) {
        // libtiff's message says where the write failed; errno says why (a full disk).
        const std::string why = errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : "";
        throw std::runtime_error("cannot write " + path.string() + ": " + messages.errors + why);
      }
    }
  }  // TIFFClose flushes
  if (!messages.errors.empty()) {
    throw std::runtime_error("cannot write " + path.string() + ": " + messages.errors);
  }
  file.commit();
}

}  // namespace

void write_tiff_stack(const std::filesystem::path& path, std::span<const std::uint8_t> values,
                      const TiffStackInfo& info) {
  write_stack(path, values, info);
}
void write_tiff_stack(const std::filesystem::path& path, std::span<const std::uint16_t> values,
                      const TiffStackInfo& info) {
  write_stack(path, values, info);
}
void write_tiff_stack(const std::filesystem::path& path, std::span<const float> values,
                      const TiffStackInfo& info) {
  write_stack(path, values, info);
}

}  // namespace filosim
