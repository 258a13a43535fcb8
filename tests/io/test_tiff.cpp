// TIFF stacks: round trips of the three sample types with their calibration, atomic writing,
// bad input, and an independent reader (python3-tifffile) checking what Fiji and tifffile see.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/error.h"
#include "io/tiff.h"
#include "support/test_paths.h"

namespace filosim {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(::filosim::test::binary_dir()) / "tests" / "io" / "scratch";
  fs::create_directories(dir);
  return dir / name;
}

// The value at voxel (i, j, k) of every test stack, for both readers.
double pattern(int i, int j, int k) { return (i + 3 * j + 7 * k) % 251; }

template <class T>
std::vector<T> pattern_values(const Vec3i& d, double scale) {
  std::vector<T> v;
  for (int k = 0; k < d.z(); ++k) {
    for (int j = 0; j < d.y(); ++j) {
      for (int i = 0; i < d.x(); ++i) v.push_back(static_cast<T>(pattern(i, j, k) * scale));
    }
  }
  return v;
}

template <class T>
void round_trip(const std::string& name, double scale, int bits, TiffSampleFormat format) {
  const Vec3i dims(13, 7, 5);
  const TiffStackInfo info{dims, Vec3(0.126, 0.25, 1.5), 120.0};
  const std::vector<T> values = pattern_values<T>(dims, scale);
  const fs::path path = scratch(name);
  write_tiff_stack(path, std::span<const T>(values), info);
  const TiffStack stack = read_tiff_stack(path);
  EXPECT_EQ(stack.dims, dims);
  EXPECT_EQ(stack.bits_per_sample, bits);
  EXPECT_EQ(stack.format, format);
  ASSERT_EQ(stack.values.size(), values.size());
  for (std::size_t n = 0; n < values.size(); ++n) {
    ASSERT_EQ(stack.values[n], static_cast<float>(values[n])) << n;
  }
  ASSERT_TRUE(stack.voxel_size_um.has_value());
  EXPECT_NEAR(stack.voxel_size_um->x(), 0.126, 1e-7);
  EXPECT_NEAR(stack.voxel_size_um->y(), 0.25, 1e-7);
  EXPECT_DOUBLE_EQ(stack.voxel_size_um->z(), 1.5);
  ASSERT_TRUE(stack.frame_interval_s.has_value());
  EXPECT_DOUBLE_EQ(*stack.frame_interval_s, 120.0);
  EXPECT_EQ(stack.description.rfind("ImageJ=", 0), 0u);
}

TEST(TiffStack, RoundTripUint8) {
  round_trip<std::uint8_t>("u8.tif", 1.0, 8, TiffSampleFormat::unsigned_integer);
}
TEST(TiffStack, RoundTripUint16) {
  round_trip<std::uint16_t>("u16.tif", 257.0, 16, TiffSampleFormat::unsigned_integer);
}
TEST(TiffStack, RoundTripFloat32) {
  round_trip<float>("f32.tif", 0.37, 32, TiffSampleFormat::floating_point);
}

TEST(TiffStack, WritesAtomicallyAndLeavesNoTemporaryFile) {
  const fs::path path = scratch("atomic.tif");
  const std::vector<std::uint16_t> values(4 * 3 * 2, 7);
  write_tiff_stack(path, std::span<const std::uint16_t>(values),
                   {Vec3i(4, 3, 2), Vec3::Ones(), {}});
  for (const auto& entry : fs::directory_iterator(path.parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
  // A size mismatch writes nothing and keeps the old file.
  EXPECT_THROW(write_tiff_stack(path, std::span<const std::uint16_t>(values),
                                {Vec3i(5, 3, 2), Vec3::Ones(), {}}),
               std::invalid_argument);
  EXPECT_EQ(read_tiff_stack(path).dims, Vec3i(4, 3, 2));
}

TEST(TiffStack, RejectsWhatIsNotAStack) {
  const fs::path path = scratch("not_a_tiff.tif");
  std::ofstream(path) << "hello";
  EXPECT_THROW(read_tiff_stack(path), InputError);
  EXPECT_THROW(read_tiff_stack(scratch("missing.tif")), InputError);
}

// The first python3 (on PATH, then Debian's) that has tifffile and numpy, or "".
std::string python_with_tifffile() {
  for (const char* python : {"python3", "/usr/bin/python3"}) {
    const std::string probe = std::string(python) + " -c 'import tifffile, numpy' > /dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return python;
  }
  return "";
}

constexpr const char* kCheckScript = R"PY(
import sys
import numpy as np
import tifffile
path, dtype = sys.argv[1], sys.argv[2]
nz, ny, nx = (int(a) for a in sys.argv[3:6])
vx, vy, vz = (float(a) for a in sys.argv[6:9])
scale = float(sys.argv[9])
def fail(message):
    print(path + ": " + message)
    sys.exit(1)
with tifffile.TiffFile(path) as tif:
    if not tif.is_imagej: fail("not an ImageJ file")
    if tif.is_bigtiff: fail("BigTIFF")
    data = tif.asarray()
    if data.dtype != np.dtype(dtype): fail("dtype %s" % data.dtype)
    if data.shape != (nz, ny, nx): fail("shape %s" % (data.shape,))
    k, j, i = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    expected = (((i + 3 * j + 7 * k) % 251) * scale).astype(dtype)
    if not np.array_equal(data, expected): fail("values differ")
    ij = tif.imagej_metadata
    if ij.get("images") != nz or ij.get("slices") != nz: fail("images/slices %s" % ij)
    if abs(ij["spacing"] - vz) > 1e-12 * vz: fail("spacing %s" % ij["spacing"])
    if ij.get("unit") not in ("um", "micron", "\u00b5m"): fail("unit %s" % ij.get("unit"))
    page = tif.pages[0]
    if page.compression != 1: fail("compressed")
    for tag, v in (("XResolution", vx), ("YResolution", vy)):
        num, den = page.tags[tag].value
        if abs(den / num - v) > 1e-6 * v: fail("%s %s" % (tag, (num, den)))
    if page.tags["ResolutionUnit"].value != 1: fail("ResolutionUnit")
print("ok")
)PY";

TEST(TiffStack, ReadByTifffileWithCalibration) {
  const std::string python = python_with_tifffile();
  if (python.empty()) {
    GTEST_SKIP() << "python3 with tifffile and numpy not found (Debian: python3-tifffile)";
  }
  const fs::path script = scratch("check_tiff.py");
  std::ofstream(script) << kCheckScript;
  const Vec3i dims(21, 11, 6);
  const Vec3 voxel(0.126, 0.126, 1.0);
  const auto check = [&](const fs::path& path, const char* dtype, double scale) {
    const std::string cmd = python + " " + script.string() + " " + path.string() + " " + dtype +
                            " 6 11 21 0.126 0.126 1.0 " + std::to_string(scale);
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  };
  const TiffStackInfo info{dims, voxel, 120.0};
  const auto u8 = pattern_values<std::uint8_t>(dims, 1.0);
  const auto u16 = pattern_values<std::uint16_t>(dims, 200.0);
  const auto f32 = pattern_values<float>(dims, 0.5);
  write_tiff_stack(scratch("py_u8.tif"), std::span<const std::uint8_t>(u8), info);
  write_tiff_stack(scratch("py_u16.tif"), std::span<const std::uint16_t>(u16), info);
  write_tiff_stack(scratch("py_f32.tif"), std::span<const float>(f32), info);
  check(scratch("py_u8.tif"), "uint8", 1.0);
  check(scratch("py_u16.tif"), "uint16", 200.0);
  check(scratch("py_f32.tif"), "float32", 0.5);
}

}  // namespace
}  // namespace filosim
