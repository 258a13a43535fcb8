// FFT convolution against the direct sum, borders, reuse, and independence of the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <tbb/global_control.h>

#include "common/random.h"
#include "direct_convolution.h"
#include "render/convolution.h"

namespace filosim {
namespace {

Volume random_volume(const Vec3i& dims, RandomStream rng) {
  Volume v(dims);
  for (float& x : v.values()) x = static_cast<float>(rng.uniform());
  return v;
}

using test::direct_convolution;

double max_abs(const Volume& v) {
  double m = 0.0;
  for (float x : v.values()) m = std::max(m, std::abs(double(x)));
  return m;
}

TEST(FftConvolver, FastSizes) {
  EXPECT_EQ(FftConvolver::fast_size(1), 1);
  EXPECT_EQ(FftConvolver::fast_size(11), 12);
  EXPECT_EQ(FftConvolver::fast_size(97), 100);   // not 98 = 2 · 7²
  EXPECT_EQ(FftConvolver::fast_size(557), 560);  // 2⁴ · 35
  EXPECT_EQ(FftConvolver::fast_size(565), 576);  // not 567 = 3⁴ · 7
  EXPECT_EQ(FftConvolver::fast_size(679), 720);  // not 686 = 2 · 7³ nor 700 = 2² · 175
  EXPECT_EQ(FftConvolver::fast_size(149), 160);  // not 150 = 2 · 75
  EXPECT_EQ(FftConvolver::fast_size(341), 360);  // not 343 = 7³ nor 350 = 2 · 175
  EXPECT_EQ(FftConvolver::fast_size(25, true), 28);
  EXPECT_EQ(FftConvolver::fast_size(45), 45);
  EXPECT_EQ(FftConvolver::fast_size(45, true), 48);
}

TEST(FftConvolver, EqualsDirectConvolution) {
  const RandomStream rng = RandomStream(11).child("convolution");
  // Odd and even kernels, kernels larger than the volume along an axis, odd volume sizes.
  const Vec3i volumes[] = {{21, 17, 13}, {16, 9, 24}, {7, 30, 5}};
  const Vec3i kernels[] = {{7, 5, 9}, {4, 6, 3}, {11, 3, 8}};
  for (int t = 0; t < 3; ++t) {
    const Volume in = random_volume(volumes[t], rng.child("volume", t));
    const Volume kernel = random_volume(kernels[t], rng.child("kernel", t));
    const Volume expected = direct_convolution(in, kernel);
    Volume got = in;
    FftConvolver convolver(in.dims(), kernel);
    convolver.convolve(got);
    double worst = 0.0;
    for (std::size_t n = 0; n < got.size(); ++n) {
      worst = std::max(worst, std::abs(double(got[n]) - expected[n]));
    }
    EXPECT_LT(worst / max_abs(expected), 1e-5) << "case " << t;
  }
}

TEST(FftConvolver, NoWrapAroundAcrossBorders) {
  // A point at one border and a wide kernel: what spreads beyond the border must vanish (with
  // too little padding it would wrap onto the opposite border); near the point the result is
  // the kernel itself.
  const Vec3i dims(24, 20, 16);
  Volume kernel(Vec3i(15, 13, 11), Vec3::Ones(), Vec3::Zero(), 1.0f);
  Volume v(dims);
  v(0, 0, 0) = 1.0f;
  FftConvolver convolver(dims, kernel);
  convolver.convolve(v);
  for (int k = 0; k < dims.z(); ++k) {
    for (int j = 0; j < dims.y(); ++j) {
      for (int i = 0; i < dims.x(); ++i) {
        const bool reached = i <= 7 && j <= 6 && k <= 5;  // within the kernel's half-widths
        EXPECT_NEAR(v(i, j, k), reached ? 1.0 : 0.0, 1e-6) << i << " " << j << " " << k;
      }
    }
  }
}

TEST(FftConvolver, ReusedAcrossCallsWithTheSameResult) {
  const RandomStream rng = RandomStream(5).child("reuse");
  const Volume kernel = random_volume(Vec3i(5, 5, 7), rng.child("kernel"));
  const Volume a = random_volume(Vec3i(30, 20, 12), rng.child("a"));
  const Volume b = random_volume(Vec3i(30, 20, 12), rng.child("b"));
  FftConvolver convolver(a.dims(), kernel);
  Volume a1 = a, b1 = b, a2 = a;
  convolver.convolve(a1);
  convolver.convolve(b1);
  convolver.convolve(a2);
  EXPECT_EQ(std::memcmp(a1.data(), a2.data(), a1.size() * sizeof(float)), 0);
  Volume wrong(Vec3i(3, 3, 3));
  EXPECT_THROW(convolver.convolve(wrong), std::invalid_argument);
}

TEST(FftConvolver, ByteIdenticalForOneAndTwoThreads) {
  const RandomStream rng = RandomStream(9).child("threads");
  const Volume kernel = random_volume(Vec3i(9, 9, 15), rng.child("kernel"));
  const Volume in = random_volume(Vec3i(96, 80, 48), rng.child("volume"));
  Volume one = in, two = in;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    FftConvolver convolver(in.dims(), kernel);
    convolver.convolve(one);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    FftConvolver convolver(in.dims(), kernel);
    convolver.convolve(two);
  }
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(float)), 0);
}

}  // namespace
}  // namespace filosim
