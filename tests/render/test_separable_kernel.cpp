// Which PSFs separate into three 1D factors: the Gaussian does at every sampling (within float
// rounding, well inside the tolerance), Born–Wolf does not, nor a product with one voxel moved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/psf.h"
#include "render/separable_kernel.h"

namespace filosim {
namespace {

// max |K − x ⊗ y ⊗ z| / peak.
double residual(const Volume& kernel, const SeparableKernel& f) {
  double worst = 0.0, peak = 0.0;
  for (int k = 0; k < kernel.nz(); ++k) {
    for (int j = 0; j < kernel.ny(); ++j) {
      for (int i = 0; i < kernel.nx(); ++i) {
        const double v = kernel(i, j, k);
        peak = std::max(peak, v);
        worst = std::max(worst, std::abs(v - f.x[i] * f.y[j] * f.z[k]));
      }
    }
  }
  return worst / peak;
}

double sum_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

TEST(SeparableKernel, GaussianPsfsSeparateWellInsideTheTolerance) {
  for (bool confocal : {false, true}) {
    for (const Vec3& voxel :
         {Vec3(0.063, 0.063, 0.125), Vec3(0.03, 0.033, 0.05), Vec3(0.126, 0.126, 0.25)}) {
      PsfSpec spec;
      spec.confocal = confocal;
      PsfSampling sampling;
      sampling.voxel_size_um = voxel;
      const Volume psf = make_psf(spec, sampling);
      const auto f = separate_kernel(psf);
      ASSERT_TRUE(f.has_value()) << confocal << " " << voxel.transpose();
      ASSERT_EQ(f->x.size(), static_cast<std::size_t>(psf.nx()));
      ASSERT_EQ(f->z.size(), static_cast<std::size_t>(psf.nz()));
      // Measured: at most 7e-8 of the peak over these samplings.
      EXPECT_LT(residual(psf, *f), 0.2 * kSeparableTolerance);
      EXPECT_NEAR(sum_of(f->x), 1.0, 1e-12);
      EXPECT_NEAR(sum_of(f->y), 1.0, 1e-12);
      EXPECT_NEAR(sum_of(f->z), volume_sum(psf), 1e-12);
    }
  }
}

TEST(SeparableKernel, CroppedByThePhantomTheGaussianStillSeparates) {
  PsfSampling sampling;
  sampling.voxel_size_um = Vec3(0.063, 0.063, 0.125);
  sampling.max_half_extent_um = Vec3(0.1, 0.2, 0.3);  // a tiny phantom cuts the box
  const Volume psf = make_psf(PsfSpec{}, sampling);
  EXPECT_EQ(psf.dims(), Vec3i(3, 7, 5));
  EXPECT_TRUE(separate_kernel(psf).has_value());
}

TEST(SeparableKernel, BornWolfIsNotSeparable) {
  PsfSpec spec;
  spec.model = PsfModel::born_wolf;
  PsfSampling sampling;
  sampling.voxel_size_um = Vec3(0.063, 0.063, 0.125);
  EXPECT_FALSE(separate_kernel(make_psf(spec, sampling)).has_value());
}

TEST(SeparableKernel, AProductWithOneVoxelMovedIsNot) {
  const double x[] = {0.2, 0.5, 0.3}, y[] = {0.1, 0.6, 0.2, 0.1}, z[] = {1.0, 3.0};
  Volume k(Vec3i(3, 4, 2));
  for (int c = 0; c < 2; ++c) {
    for (int b = 0; b < 4; ++b) {
      for (int a = 0; a < 3; ++a) k(a, b, c) = static_cast<float>(x[a] * y[b] * z[c]);
    }
  }
  const auto f = separate_kernel(k);
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->x[1], 0.5, 1e-7);
  EXPECT_NEAR(f->y[2], 0.2, 1e-7);
  EXPECT_NEAR(f->z[1], 3.0, 1e-6);
  Volume moved = k;
  moved(2, 1, 0) *= 1.0f + 1e-4f;
  EXPECT_FALSE(separate_kernel(moved).has_value());
  moved = k;
  moved(0, 0, 0) = -moved(0, 0, 0);
  EXPECT_FALSE(separate_kernel(moved).has_value());
  EXPECT_FALSE(separate_kernel(Volume(Vec3i(3, 3, 3))).has_value());  // zero sum
}

}  // namespace
}  // namespace filosim
