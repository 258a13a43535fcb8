// Reading 3D TIFF stacks.
#include "io/tiff.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <vector>

#include "common/error.h"
#include "io/tiff_handle.h"

namespace filosim {
namespace {

using tiff_detail::open_tiff;
using tiff_detail::TiffHandle;
using tiff_detail::TiffMessages;

struct PageLayout {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint16_t bits = 0;
  std::uint16_t samples = 0;
  std::uint16_t format = SAMPLEFORMAT_UINT;
  bool operator==(const PageLayout&) const = default;
};

PageLayout layout_of(TIFF* t) {
  PageLayout p;
  TIFFGetField(t, TIFFTAG_IMAGEWIDTH, &p.width);
  TIFFGetField(t, TIFFTAG_IMAGELENGTH, &p.height);
  TIFFGetFieldDefaulted(t, TIFFTAG_BITSPERSAMPLE, &p.bits);
  TIFFGetFieldDefaulted(t, TIFFTAG_SAMPLESPERPIXEL, &p.samples);
  TIFFGetFieldDefaulted(t, TIFFTAG_SAMPLEFORMAT, &p.format);
  return p;
}

template <class T>
void convert_row(const unsigned char* raw, float* out, std::uint32_t n) {
  for (std::uint32_t i = 0; i < n; ++i) {
    T v;
    std::memcpy(&v, raw + i * sizeof(T), sizeof(T));
    out[i] = static_cast<float>(v);
  }
}

using RowConverter = void (*)(const unsigned char*, float*, std::uint32_t);

RowConverter converter_for(const PageLayout& p) {
  switch (p.format) {
    case SAMPLEFORMAT_UINT:
      if (p.bits == 8) return convert_row<std::uint8_t>;
      if (p.bits == 16) return convert_row<std::uint16_t>;
      if (p.bits == 32) return convert_row<std::uint32_t>;
      break;
    case SAMPLEFORMAT_INT:
      if (p.bits == 8) return convert_row<std::int8_t>;
      if (p.bits == 16) return convert_row<std::int16_t>;
      if (p.bits == 32) return convert_row<std::int32_t>;
      break;
    case SAMPLEFORMAT_IEEEFP:
      if (p.bits == 32) return convert_row<float>;
      if (p.bits == 64) return convert_row<double>;
      break;
    default: break;
  }
  return nullptr;
}

// ImageJ's "key=value" lines.
std::map<std::string, std::string> imagej_fields(const std::string& description) {
  std::map<std::string, std::string> fields;
  if (description.rfind("ImageJ=", 0) != 0) return fields;
  std::istringstream lines(description);
  std::string line;
  while (std::getline(lines, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) fields[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return fields;
}

// µm per unit of ImageJ's `unit=` (0 when unknown).
double micrometres_per(const std::string& unit) {
  if (unit == "um" || unit == "micron" || unit == "microns" || unit == "\xC2\xB5m" ||
      unit == "\\u00B5m") {
    return 1.0;
  }
  if (unit == "nm") return 1e-3;
  if (unit == "mm") return 1e3;
  if (unit == "cm") return 1e4;
  return 0.0;
}

std::optional<double> number(const std::map<std::string, std::string>& fields,
                             const std::string& key) {
  const auto it = fields.find(key);
  if (it == fields.end()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// The calibration written by ImageJ (resolution unit none + unit=) or by a centimetre or inch
// resolution unit (then z from spacing in ImageJ's unit, else unknown).
std::optional<Vec3> voxel_size_of(TIFF* t, const std::map<std::string, std::string>& fields) {
  float xres = 0.0f, yres = 0.0f;
  std::uint16_t unit = RESUNIT_NONE;
  if (!TIFFGetField(t, TIFFTAG_XRESOLUTION, &xres) ||
      !TIFFGetField(t, TIFFTAG_YRESOLUTION, &yres) || !(xres > 0.0f) || !(yres > 0.0f)) {
    return std::nullopt;
  }
  TIFFGetFieldDefaulted(t, TIFFTAG_RESOLUTIONUNIT, &unit);
  const auto named = fields.find("unit");
  const double imagej_unit = named == fields.end() ? 0.0 : micrometres_per(named->second);
  double xy_unit = 0.0;
  if (unit == RESUNIT_NONE) xy_unit = imagej_unit;
  if (unit == RESUNIT_CENTIMETER) xy_unit = 1e4;
  if (unit == RESUNIT_INCH && named != fields.end()) xy_unit = 25400.0;
  const std::optional<double> spacing = number(fields, "spacing");
  if (!(xy_unit > 0.0) || !spacing || !(imagej_unit > 0.0) || !(*spacing > 0.0)) {
    return std::nullopt;
  }
  return Vec3(xy_unit / xres, xy_unit / yres, *spacing * imagej_unit);
}

}  // namespace

TiffStack read_tiff_stack(const std::filesystem::path& path) {
  const SourceLocation where{path.string(), 0, 0, ""};
  TiffMessages messages;
  TiffHandle tif = open_tiff(path, "r", messages);
  if (!tif) throw InputError(where, "cannot open as TIFF: " + messages.errors);
  TIFF* t = tif.get();
  const PageLayout first = layout_of(t);
  const RowConverter convert = converter_for(first);
  if (first.samples != 1 || convert == nullptr || first.width == 0 || first.height == 0) {
    throw InputError(where,
                     "expected single-channel pages of 8/16/32-bit integers or 32/64-bit "
                     "floats, found " +
                         std::to_string(first.samples) + " samples of " +
                         std::to_string(first.bits) + " bits");
  }
  TiffStack stack;
  stack.bits_per_sample = first.bits;
  stack.format = first.format == SAMPLEFORMAT_IEEEFP ? TiffSampleFormat::floating_point
                 : first.format == SAMPLEFORMAT_INT  ? TiffSampleFormat::signed_integer
                                                     : TiffSampleFormat::unsigned_integer;
  char* description = nullptr;
  if (TIFFGetField(t, TIFFTAG_IMAGEDESCRIPTION, &description) && description) {
    stack.description = description;
  }
  const auto fields = imagej_fields(stack.description);
  stack.voxel_size_um = voxel_size_of(t, fields);
  stack.frame_interval_s = number(fields, "finterval");

  std::vector<unsigned char> raw(static_cast<std::size_t>(TIFFScanlineSize(t)));
  int pages = 0;
  do {
    if (!(layout_of(t) == first)) {
      throw InputError(where, "page " + std::to_string(pages + 1) + " differs from the first");
    }
    if (TIFFIsTiled(t)) throw InputError(where, "tiled TIFF pages are not supported");
    const std::size_t offset = stack.values.size();
    stack.values.resize(offset + static_cast<std::size_t>(first.width) * first.height);
    for (std::uint32_t row = 0; row < first.height; ++row) {
      if (TIFFReadScanline(t, raw.data(), row) < 0) {
        throw InputError(where,
                         "cannot read page " + std::to_string(pages + 1) + ": " + messages.errors);
      }
      convert(raw.data(), stack.values.data() + offset + std::size_t{row} * first.width,
              first.width);
    }
    ++pages;
  } while (TIFFReadDirectory(t));
  if (!messages.errors.empty()) throw InputError(where, messages.errors);
  stack.dims = Vec3i(static_cast<int>(first.width), static_cast<int>(first.height), pages);
  return stack;
}

}  // namespace filosim
