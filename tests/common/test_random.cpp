#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "common/random.h"

namespace filosim {
namespace {

TEST(RandomStream, SameSeedAndNameGiveSameNumbers) {
  RandomStream a = RandomStream(7).child("cell", 2);
  RandomStream b = RandomStream(7).child("cell", 2);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(RandomStream, SubstreamsDifferByNameIndexAndSeed) {
  const auto first = [](RandomStream s) { return s.next_u64(); };
  const RandomStream root(7);
  EXPECT_NE(first(root.child("cell", 1)), first(root.child("cell", 2)));
  EXPECT_NE(first(root.child("cell", 1)), first(root.child("texture", 1)));
  EXPECT_NE(first(root.child("cell", 1)), first(RandomStream(8).child("cell", 1)));
  EXPECT_NE(first(root.at(1)), first(root.at(2)));
  // A family member does not depend on how far the parent has advanced.
  RandomStream advanced = root;
  for (int i = 0; i < 10; ++i) advanced.next_u64();
  EXPECT_EQ(first(advanced.at(5)), first(root.at(5)));
}

TEST(RandomStream, UniformMoments) {
  RandomStream s = RandomStream(1).child("test");
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = s.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_NEAR(var, 1.0 / 12.0, 0.002);
}

TEST(RandomStream, UniformIntCoversInclusiveRange) {
  RandomStream s = RandomStream(3).child("int");
  std::vector<int> hits(5, 0);
  for (int i = 0; i < 50000; ++i) ++hits[static_cast<std::size_t>(s.uniform_int(0, 4))];
  for (int h : hits) EXPECT_NEAR(h, 10000, 400);
}

TEST(RandomStream, NormalMoments) {
  RandomStream s = RandomStream(2).child("normal");
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = s.normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

TEST(RandomStream, NormalsComeInBoxMullerPairs) {
  // Regression guard for the lazily evaluated second normal: a pair is r cos φ, r sin φ of one
  // uniform_open and one uniform, bit for bit, and the third normal starts a new pair.
  RandomStream s = RandomStream(3).child("pairs");
  RandomStream copy = s;
  for (int pair = 0; pair < 1000; ++pair) {
    const double r = std::sqrt(-2.0 * std::log(copy.uniform_open()));
    const double phi = 2.0 * std::numbers::pi * copy.uniform();
    ASSERT_EQ(s.normal(), r * std::cos(phi));
    ASSERT_EQ(s.normal(), r * std::sin(phi));
  }
}

TEST(RandomStream, PoissonByMultiplicationDrawsWhatPoissonDraws) {
  // The camera's dark current uses the cached exp(−mean); its draws are poisson(mean)'s.
  for (double mu : {0.06, 1.0, 3.0, 9.99}) {
    RandomStream a = RandomStream(6).child("poisson", static_cast<std::uint64_t>(mu * 100));
    RandomStream b = a;
    const double limit = std::exp(-mu);
    for (int i = 0; i < 10000; ++i) {
      ASSERT_EQ(a.poisson(mu), b.poisson_by_multiplication(limit)) << mu << " " << i;
    }
    EXPECT_EQ(a.next_u64(), b.next_u64());  // and they used the same uniforms
  }
}

class PoissonMoments : public ::testing::TestWithParam<double> {};

TEST_P(PoissonMoments, MeanAndVarianceEqualTheParameter) {
  const double mu = GetParam();
  RandomStream s = RandomStream(4).child("poisson");
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double k = static_cast<double>(s.poisson(mu));
    ASSERT_GE(k, 0.0);
    sum += k;
    sum2 += k * k;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // Five standard errors of the sample mean and variance.
  EXPECT_NEAR(mean, mu, 5.0 * std::sqrt(mu / n));
  EXPECT_NEAR(var, mu, 5.0 * mu * std::sqrt(2.0 / n) + 5.0 * std::sqrt(mu / n));
}

INSTANTIATE_TEST_SUITE_P(SmallAndLargeMeans, PoissonMoments,
                         ::testing::Values(0.06, 1.0, 5.5, 9.99, 10.0, 37.5, 1000.0));

TEST(RandomStream, UnitVectorsAreUnitAndCentred) {
  RandomStream s = RandomStream(5).child("sphere");
  Vec3 sum = Vec3::Zero();
  for (int i = 0; i < 100000; ++i) {
    const Vec3 v = s.unit_vector();
    ASSERT_NEAR(v.norm(), 1.0, 1e-12);
    sum += v;
  }
  EXPECT_LT((sum / 100000).norm(), 0.01);
}

}  // namespace
}  // namespace filosim
