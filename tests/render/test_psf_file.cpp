// A measured PSF (psf.model = "file") resampled onto the phantom grid: centred on the bead,
// widths kept, unit sum, and read from a TIFF written by io/tiff.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/error.h"
#include "io/tiff.h"
#include "render/psf.h"
#include "render/psf_file.h"
#include "support/test_paths.h"

namespace filosim {
namespace {

// A Gaussian bead of σ (x, y, z) centred at `focus` (voxel-centre coordinates) on a stack;
// where it is below 1e-6 of its peak, `floor` (a background-subtracted stack's negative noise).
Volume gaussian_bead(const Vec3i& dims, const Vec3& voxel, const Vec3& focus, const Vec3& sigma,
                     float floor) {
  Volume v(dims, voxel);
  for (int k = 0; k < dims.z(); ++k) {
    for (int j = 0; j < dims.y(); ++j) {
      for (int i = 0; i < dims.x(); ++i) {
        const Vec3 d = (Vec3(i, j, k) - focus).cwiseProduct(voxel).cwiseQuotient(sigma);
        const double g = std::exp(-0.5 * d.squaredNorm());
        v(i, j, k) = g < 1e-6 ? floor : static_cast<float>(1000.0 * g);
      }
    }
  }
  return v;
}

// First and second central moments of the PSF along each axis, in µm from its centre voxel.
void moments(const Volume& psf, Vec3& mean, Vec3& variance) {
  const Vec3i c = psf.dims() / 2;
  Vec3 m1 = Vec3::Zero(), m2 = Vec3::Zero();
  double total = 0.0;
  for (int k = 0; k < psf.nz(); ++k) {
    for (int j = 0; j < psf.ny(); ++j) {
      for (int i = 0; i < psf.nx(); ++i) {
        const Vec3 p = Vec3(i - c.x(), j - c.y(), k - c.z()).cwiseProduct(psf.voxel_size_um());
        m1 += psf(i, j, k) * p;
        m2 += psf(i, j, k) * p.cwiseProduct(p);
        total += psf(i, j, k);
      }
    }
  }
  mean = m1 / total;
  variance = m2 / total - mean.cwiseProduct(mean);
}

TEST(MeasuredPsf, ResampledBeadIsCentredAndKeepsItsWidth) {
  const Vec3 sigma(0.2, 0.2, 0.6);
  const Vec3 in_voxel(0.02, 0.02, 0.05);
  // Off-centre bead, with negative noise far out that must not count (it would pull the
  // variance down by several per cent).
  const Volume bead =
      gaussian_bead(Vec3i(101, 96, 91), in_voxel, Vec3(47.3, 51.6, 45.2), sigma, -5.0f);
  const Vec3 out_voxel(0.04, 0.04, 0.1);
  const Volume psf = resample_measured_psf(bead, out_voxel, Vec3::Constant(1e9), 1e-4);
  EXPECT_NEAR(volume_sum(psf), 1.0, 1e-5);
  EXPECT_EQ(psf.nx() % 2, 1);
  Vec3 mean, variance;
  moments(psf, mean, variance);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(mean[a], 0.0, 0.02 * out_voxel[a]) << a;
    // Averaging over the target voxel and trilinear interpolation add at most v² / 4 each.
    const double extra = (out_voxel[a] * out_voxel[a] + in_voxel[a] * in_voxel[a]) / 4.0;
    EXPECT_GT(variance[a], sigma[a] * sigma[a] * 0.99) << a;
    EXPECT_LT(variance[a], (sigma[a] * sigma[a] + extra) * 1.01) << a;
  }
}

TEST(MeasuredPsf, SameGridAddsTheKnownVoxelAverage) {
  // On the same grid with the bead on a voxel centre, each target value is the mean of the
  // trilinear interpolant over the voxel: 3/4 of the sample plus 1/8 of each neighbour per axis,
  // which adds exactly v² / 4 to the variance.
  const Vec3 sigma(0.15, 0.18, 0.5);
  const Vec3 voxel(0.05, 0.05, 0.1);
  const Volume bead = gaussian_bead(Vec3i(61, 61, 61), voxel, Vec3(30, 30, 30), sigma, 0.0f);
  const Volume psf = resample_measured_psf(bead, voxel, Vec3::Constant(1e9), 1e-6);
  Vec3 mean, variance;
  moments(psf, mean, variance);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(mean[a], 0.0, 1e-6);
    EXPECT_NEAR(variance[a], sigma[a] * sigma[a] + voxel[a] * voxel[a] / 4.0,
                2e-3 * sigma[a] * sigma[a])
        << a;
  }
}

TEST(MeasuredPsf, FromATiffFile) {
  const auto path =
      std::filesystem::path(::filosim::test::binary_dir()) / "tests" / "render" / "bead.tif";
  const Vec3 voxel(0.03, 0.03, 0.08);
  const Volume bead =
      gaussian_bead(Vec3i(41, 41, 31), voxel, Vec3(20, 20, 15), Vec3(0.1, 0.1, 0.3), 0);
  write_tiff_stack(path, bead.values(), TiffStackInfo{bead.dims(), voxel, {}});
  const TiffStack stack = read_tiff_stack(path);
  Volume measured(stack.dims, Vec3(0.03, 0.03, 0.08));  // psf.voxel_size
  std::copy(stack.values.begin(), stack.values.end(), measured.data());
  PsfSpec spec;
  spec.model = PsfModel::file;
  PsfSampling sampling;
  sampling.voxel_size_um = Vec3(0.063, 0.063, 0.125);
  const Volume psf = make_psf(spec, sampling, &measured);
  EXPECT_NEAR(volume_sum(psf), 1.0, 1e-5);
  EXPECT_THROW(make_psf(spec, sampling, nullptr), InputError);
  std::filesystem::remove(path);
}

TEST(MeasuredPsf, RejectsAnEmptyOrDarkStack) {
  EXPECT_THROW(resample_measured_psf(Volume(), Vec3::Ones(), Vec3::Ones(), 1e-3), InputError);
  EXPECT_THROW(resample_measured_psf(Volume(Vec3i(5, 5, 5), Vec3::Ones(), Vec3::Zero(), -1.0f),
                                     Vec3::Ones(), Vec3::Ones(), 1e-3),
               InputError);
}

// Found by tools/fuzz psf: a float stack holding a NaN gave a NaN focus and undefined behaviour
// (NaN cast to int) in the interpolation; an infinity the same.
TEST(MeasuredPsf, RejectsNonFiniteValues) {
  for (const float bad : {std::nanf(""), INFINITY, -INFINITY}) {
    Volume bead = gaussian_bead(Vec3i(9, 9, 9), Vec3::Constant(0.1), Vec3::Constant(0.4),
                                Vec3::Constant(0.1), 0.0f);
    bead(2, 3, 4) = bad;
    EXPECT_THROW(resample_measured_psf(bead, Vec3::Constant(0.1), Vec3::Ones(), 1e-3), InputError)
        << bad;
  }
}

// Found by tools/fuzz psf: a stack voxel far finer than the grid's put every sub-sample outside
// the stack, and the zero PSF stopped the run as an internal NumericalError.
TEST(MeasuredPsf, AResamplingThatSeesNothingIsAnInputError) {
  const Volume bead = gaussian_bead(Vec3i(9, 9, 9), Vec3::Constant(1e-6), Vec3::Constant(4e-6),
                                    Vec3::Constant(1e-6), 0.0f);
  try {
    resample_measured_psf(bead, Vec3::Constant(0.1), Vec3::Ones(), 1e-3);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zero everywhere"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace filosim
