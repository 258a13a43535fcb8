#pragma once
// 3D TIFF stacks (docs/outputs.md, "Images"): pages = z slices (axis order Z, Y, X), one strip per
// page, uncompressed, classic TIFF (not BigTIFF), with ImageJ hyperstack metadata in the first
// page's ImageDescription (ImageJ=, images=, slices=, unit=um, spacing= z voxel size,
// finterval= when given) and XResolution / YResolution = 1 / voxel size with ResolutionUnit
// none, which is what ImageJ writes and reads (Fiji and tifffile then show the calibration).
// Every file is written under a temporary name and renamed when complete (io/atomic_file.h).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/types.h"

namespace filosim {

struct TiffStackInfo {
  Vec3i dims = Vec3i::Zero();              ///< voxels along x, y, z (z = pages), > 0
  Vec3 voxel_size_um = Vec3::Ones();       ///< > 0
  std::optional<double> frame_interval_s;  ///< ImageJ finterval [s], when known
};

/// Writes `values` (x fastest, then y, then z; dims.prod() of them) as a 3D stack. Throws
/// std::invalid_argument for a size mismatch or a non-positive voxel size, std::runtime_error
/// when libtiff fails (the final path is then left untouched).
void write_tiff_stack(const std::filesystem::path& path, std::span<const std::uint8_t> values,
                      const TiffStackInfo& info);
void write_tiff_stack(const std::filesystem::path& path, std::span<const std::uint16_t> values,
                      const TiffStackInfo& info);
void write_tiff_stack(const std::filesystem::path& path, std::span<const float> values,
                      const TiffStackInfo& info);

enum class TiffSampleFormat { unsigned_integer, signed_integer, floating_point };

/// A stack as read: every page converted to float (exact for 8- and 16-bit integers and
/// float32), x fastest, then y, then z.
struct TiffStack {
  Vec3i dims = Vec3i::Zero();
  TiffSampleFormat format = TiffSampleFormat::unsigned_integer;
  int bits_per_sample = 0;
  std::vector<float> values;
  /// From X/YResolution and the ImageJ spacing and unit (µm, nm, mm) or a centimetre/inch
  /// ResolutionUnit; absent when the file does not say.
  std::optional<Vec3> voxel_size_um;
  std::optional<double> frame_interval_s;  ///< ImageJ finterval
  std::string description;                 ///< the first page's ImageDescription
};

/// Reads a stack of single-channel pages of equal size (strips, any libtiff compression;
/// 8/16/32-bit integers, 32/64-bit floats). Throws InputError naming the file otherwise.
TiffStack read_tiff_stack(const std::filesystem::path& path);

}  // namespace filosim
