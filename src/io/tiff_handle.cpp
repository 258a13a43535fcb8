#include "io/tiff_handle.h"

#include <cstdarg>
#include <cstdio>

namespace filosim::tiff_detail {
namespace {

void append(std::string& to, const char* module, const char* fmt, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, fmt, ap);
  if (!to.empty()) to += "; ";
  if (module) to += std::string(module) + ": ";
  to += text;
}
int collect_error(TIFF*, void* user, const char* module, const char* fmt, va_list ap) {
  append(static_cast<TiffMessages*>(user)->errors, module, fmt, ap);
  return 1;
}
int collect_warning(TIFF*, void* user, const char* module, const char* fmt, va_list ap) {
  append(static_cast<TiffMessages*>(user)->warnings, module, fmt, ap);
  return 1;
}

}  // namespace

TiffHandle open_tiff(const std::filesystem::path& path, const char* mode, TiffMessages& messages) {
  TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
  TIFFOpenOptionsSetErrorHandlerExtR(options, collect_error, &messages);
  TIFFOpenOptionsSetWarningHandlerExtR(options, collect_warning, &messages);
  TiffHandle tif(TIFFOpenExt(path.c_str(), mode, options));
  TIFFOpenOptionsFree(options);
  return tif;
}

}  // namespace filosim::tiff_detail
