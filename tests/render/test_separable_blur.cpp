// The separable blur fused with the axial sum against its definition (a direct 3D convolution
// summed along z, in double) and against the FFT path, for odd and even sizes, kernels longer
// than the volume and z blocks of 1 and more; and the bytes of its result for 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <tbb/global_control.h>

#include "common/random.h"
#include "direct_convolution.h"
#include "render/convolution.h"
#include "render/separable_blur.h"
#include "render/voxel_integration.h"

namespace filosim {
namespace {

Volume random_volume(const Vec3i& dims, RandomStream rng) {
  Volume v(dims, Vec3(0.1, 0.2, 0.3), Vec3(1, 2, 3));
  for (float& x : v.values()) x = static_cast<float>(rng.uniform());
  return v;
}

// Positive factors without symmetry (a symmetric kernel would hide taps taken in reverse).
std::vector<double> random_factor(int length, RandomStream rng) {
  std::vector<double> f(static_cast<std::size_t>(length));
  for (double& x : f) x = 0.1 + rng.uniform();
  return f;
}

SeparableKernel random_kernel(const Vec3i& dims, const RandomStream& rng) {
  return {random_factor(dims.x(), rng.child("x")), random_factor(dims.y(), rng.child("y")),
          random_factor(dims.z(), rng.child("z"))};
}

Volume outer_product(const SeparableKernel& f) {
  Volume k(Vec3i(static_cast<int>(f.x.size()), static_cast<int>(f.y.size()),
                 static_cast<int>(f.z.size())));
  for (int c = 0; c < k.nz(); ++c) {
    for (int b = 0; b < k.ny(); ++b) {
      for (int a = 0; a < k.nx(); ++a) k(a, b, c) = static_cast<float>(f.x[a] * f.y[b] * f.z[c]);
    }
  }
  return k;
}

Volume summed_along_z(const Volume& fine, int block) {
  return integrate_over_output_voxels(fine, Vec3i(1, 1, block));
}

// max |a − b| / max |b|, on equal grids.
double relative_difference(const Volume& a, const Volume& b) {
  EXPECT_TRUE(a.same_grid(b));
  double worst = 0.0, scale = 0.0;
  for (std::size_t n = 0; n < b.size(); ++n) {
    worst = std::max(worst, std::abs(double(a[n]) - double(b[n])));
    scale = std::max(scale, std::abs(double(b[n])));
  }
  return worst / scale;
}

struct Case {
  Vec3i volume;
  Vec3i kernel;
  int z_block;
};

// Odd and even sizes on every axis, a single row, kernels longer than the volume on every
// axis, z blocks of 1 (plain blur), 2, 3 and 4.
const Case kCases[] = {
    {{9, 8, 12}, {5, 3, 7}, 1},  {{9, 8, 12}, {5, 3, 7}, 3},    {{10, 7, 12}, {4, 6, 2}, 4},
    {{6, 7, 4}, {13, 15, 9}, 2}, {{1, 1, 8}, {3, 3, 17}, 8},    {{16, 3, 6}, {1, 1, 1}, 2},
    {{5, 9, 6}, {9, 5, 13}, 1},  {{12, 10, 16}, {7, 7, 11}, 8},
};

// Every case of kCases: a random kernel and volume from `rng`, blurred and summed along z by
// SeparableBlur, against `reference(in, full kernel)` summed along z the same way.
template <class Reference>
void expect_every_case_matches(const RandomStream& rng, double tolerance, Reference reference) {
  for (std::size_t t = 0; t < std::size(kCases); ++t) {
    const Case& c = kCases[t];
    const SeparableKernel f = random_kernel(c.kernel, rng.child("kernel", t));
    const Volume in = random_volume(c.volume, rng.child("volume", t));
    const Volume expected = summed_along_z(reference(in, outer_product(f)), c.z_block);
    SeparableBlur blur(c.volume, f, c.z_block);
    Volume out;
    blur.blur_and_sum_z(in, out);
    ASSERT_EQ(out.dims(), expected.dims()) << "case " << t;
    EXPECT_TRUE(out.voxel_size_um().isApprox(Vec3(0.1, 0.2, 0.3 * c.z_block))) << "case " << t;
    EXPECT_EQ(out.origin_um(), in.origin_um());
    EXPECT_LT(relative_difference(out, expected), tolerance) << "case " << t;
  }
}

TEST(SeparableBlur, EqualsTheDirectConvolutionSummedAlongZ) {
  expect_every_case_matches(
      RandomStream(11).child("direct"), 2e-6,
      [](const Volume& in, const Volume& kernel) { return test::direct_convolution(in, kernel); });
}

TEST(SeparableBlur, EqualsTheFftPathSummedAlongZ) {
  expect_every_case_matches(RandomStream(12).child("fft"), 1e-5,
                            [](const Volume& in, const Volume& kernel) {
                              FftConvolver fft(in.dims(), kernel);
                              Volume blurred;
                              fft.convolve(in, blurred);
                              return blurred;
                            });
}

TEST(SeparableBlur, APointGivesTheKernelsZSumsAtItsPlace) {
  // One voxel of 1 at (2, 3, 5): output (i, j, K) = x[i − 2 + cx] y[j − 3 + cy] Σ_{z in K's
  // block} z[z − 5 + cz]; this pins the orientation of every axis (no reversed taps).
  const SeparableKernel f{{1, 2, 3}, {4, 5, 6, 7, 8}, {1, 10, 100, 1000, 10000}};
  Volume in(Vec3i(6, 7, 8));
  in(2, 3, 5) = 1.0f;
  SeparableBlur blur(in.dims(), f, 2);
  Volume out;
  blur.blur_and_sum_z(in, out);
  const auto z_sum = [&](int block) {
    double s = 0.0;
    for (int z = 2 * block; z < 2 * block + 2; ++z) {
      const int m = z - 5 + 2;
      if (m >= 0 && m < 5) s += f.z[m];
    }
    return s;
  };
  for (int k = 0; k < 4; ++k) {
    for (int j = 0; j < 7; ++j) {
      for (int i = 0; i < 6; ++i) {
        const int mi = i - 2 + 1, mj = j - 3 + 2;
        const double x = mi >= 0 && mi < 3 ? f.x[mi] : 0.0;
        const double y = mj >= 0 && mj < 5 ? f.y[mj] : 0.0;
        EXPECT_FLOAT_EQ(out(i, j, k), static_cast<float>(x * y * z_sum(k)))
            << i << " " << j << " " << k;
      }
    }
  }
}

TEST(SeparableBlur, ReusedAcrossCallsAndByteIdenticalForOneAndTwoThreads) {
  const RandomStream rng = RandomStream(13).child("threads");
  const Vec3i dims(96, 70, 48);
  const SeparableKernel f = random_kernel(Vec3i(11, 9, 13), rng.child("kernel"));
  const Volume in = random_volume(dims, rng.child("volume"));
  const auto run = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    SeparableBlur blur(dims, f, 4);
    Volume out;
    blur.blur_and_sum_z(random_volume(dims, rng.child("other")), out);
    blur.blur_and_sum_z(in, out);  // storage reused
    return out;
  };
  const Volume one = run(1), two = run(2);
  ASSERT_EQ(one.dims(), Vec3i(96, 70, 12));
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(float)), 0);
  SeparableBlur fresh(dims, f, 4);
  Volume single;
  fresh.blur_and_sum_z(in, single);
  EXPECT_EQ(std::memcmp(one.data(), single.data(), one.size() * sizeof(float)), 0);
}

TEST(SeparableBlur, RejectsDimsItCannotSum) {
  const SeparableKernel f{{1}, {1}, {1}};
  EXPECT_THROW(SeparableBlur(Vec3i(4, 4, 6), f, 4), std::invalid_argument);
  EXPECT_THROW(SeparableBlur(Vec3i(4, 0, 4), f, 1), std::invalid_argument);
  SeparableBlur blur(Vec3i(4, 4, 4), f, 2);
  Volume out;
  EXPECT_THROW(blur.blur_and_sum_z(Volume(Vec3i(4, 4, 8)), out), std::invalid_argument);
}

}  // namespace
}  // namespace filosim
