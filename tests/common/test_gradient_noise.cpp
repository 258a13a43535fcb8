#include <gtest/gtest.h>

#include <cmath>

#include "common/gradient_noise.h"

namespace filosim {
namespace {

TEST(GradientNoise, DeterministicPerStreamAndSeedDependent) {
  const GradientNoise a(RandomStream(1).child("noise"));
  const GradientNoise b(RandomStream(1).child("noise"));
  const GradientNoise c(RandomStream(2).child("noise"));
  const Vec3 p(0.37, 1.91, -2.4);
  EXPECT_EQ(a.value(p), b.value(p));
  EXPECT_NE(a.value(p), c.value(p));
}

TEST(GradientNoise, ZeroAtLatticePointsBoundedAndCentred) {
  const GradientNoise n(RandomStream(3).child("noise"));
  EXPECT_EQ(n.value(Vec3(3, -2, 7)), 0.0);
  RandomStream r = RandomStream(3).child("points");
  double sum = 0, sum2 = 0, max_abs = 0;
  const int count = 200000;
  for (int i = 0; i < count; ++i) {
    const Vec3 p(r.uniform(-50, 50), r.uniform(-50, 50), r.uniform(-50, 50));
    const double v = n.fractal(p, 2.0, 4, 0.5);
    ASSERT_LE(std::abs(v), 1.0);
    sum += v;
    sum2 += v * v;
    max_abs = std::max(max_abs, std::abs(n.value(p)));
  }
  EXPECT_NEAR(sum / count, 0.0, 0.01);
  EXPECT_GT(std::sqrt(sum2 / count), 0.1);  // not flat
  EXPECT_GT(max_abs, 0.5);                  // uses a good part of its range
}

TEST(GradientNoise, SmoothAtTheFeatureScale) {
  const GradientNoise n(RandomStream(4).child("noise"));
  const Vec3 p(1.234, 5.678, 9.1011), d(1e-4, 0, 0);
  EXPECT_LT(std::abs(n.fractal(p + d, 2.0, 4, 0.5) - n.fractal(p, 2.0, 4, 0.5)), 1e-3);
}

}  // namespace
}  // namespace filosim
