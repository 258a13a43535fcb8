#include <gtest/gtest.h>

#include <numbers>

#include "common/random.h"
#include "mechanics/rotation.h"
#include "support/finite_difference.h"

namespace filosim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Rotation, SkewIsTheCrossProductAndVeeItsInverse) {
  RandomStream rng = RandomStream(3).child("skew");
  const Vec3 a = rng.unit_vector() * 2.0, b = rng.unit_vector();
  EXPECT_TRUE(test::matrices_near(skew<double>(a) * b, a.cross(b), 1e-15));
  EXPECT_TRUE(test::matrices_near(vee<double>(skew<double>(a)), a, 1e-15));
}

TEST(Rotation, ExpMatchesAngleAxisAndLogInvertsIt) {
  RandomStream rng = RandomStream(3).child("explog");
  for (const double angle : {0.0, 1e-9, 1e-4, 0.0999, 0.1001, 0.5, 2.0, 3.0, kPi - 1e-6}) {
    const Vec3 axis = rng.unit_vector();
    const Quat q = rotation_exp<double>(angle * axis);
    const Quat expected(Eigen::AngleAxisd(angle, axis));
    EXPECT_NEAR(q.angularDistance(expected), 0.0, 1e-14) << angle;
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_TRUE(test::matrices_near(rotation_log<double>(q), angle * axis, 1e-13)) << angle;
    // q and −q are the same rotation.
    const Quat minus(-q.w(), -q.x(), -q.y(), -q.z());
    EXPECT_TRUE(test::matrices_near(rotation_log<double>(minus), angle * axis, 1e-13));
  }
}

TEST(Rotation, SeriesAndClosedFormsAgreeAtTheSwitch) {
  // θ² = 1e-2 is where the small-angle series take over: both sides must agree to roundoff.
  const Vec3 axis = Vec3(1, 2, 3).normalized();
  const Vec3 below = (0.1 - 1e-14) * axis, above = (0.1 + 1e-14) * axis;
  EXPECT_TRUE(
      test::matrices_near(left_jacobian<double>(below), left_jacobian<double>(above), 1e-13));
  EXPECT_TRUE(test::matrices_near(left_jacobian_inverse<double>(below),
                                  left_jacobian_inverse<double>(above), 1e-13));
  EXPECT_NEAR(rotation_exp<double>(below).angularDistance(rotation_exp<double>(above)), 0.0, 1e-13);
  ASSERT_LT(below.squaredNorm(), 1e-2);
  ASSERT_GT(above.squaredNorm(), 1e-2);
  // The logarithm switches at tan²(θ/2) = 1e-2.
  const double switch_angle = 2.0 * std::atan(0.1);
  for (const double angle : {switch_angle * (1 - 1e-14), switch_angle * (1 + 1e-14)}) {
    EXPECT_TRUE(test::matrices_near(rotation_log<double>(rotation_exp<double>(angle * axis)),
                                    angle * axis, 1e-15));
  }
}

TEST(Rotation, LeftJacobianInverseIsTheDerivativeOfLogUnderSpatialPerturbation) {
  RandomStream rng = RandomStream(3).child("jacobian");
  for (const double angle : {0.0, 0.05, 0.7, 2.5}) {
    const Vec3 theta = angle * rng.unit_vector();
    const Quat q = rotation_exp<double>(theta);
    const auto f = [&](const VecX& e) -> VecX {
      return rotation_log<double>(rotation_exp<double>(Vec3(e)) * q);
    };
    EXPECT_TRUE(test::jacobian_matches_finite_differences(f, left_jacobian_inverse<double>(theta),
                                                          1e-6, 1e-8));
    EXPECT_TRUE(
        test::matrices_near(left_jacobian<double>(theta) * left_jacobian_inverse<double>(theta),
                            Mat3::Identity(), 1e-13));
  }
}

TEST(Rotation, SpatialUpdateAndDifference) {
  RandomStream rng = RandomStream(3).child("update");
  const Quat q(Eigen::AngleAxisd(1.0, rng.unit_vector()));
  const Vec3 d = 0.3 * rng.unit_vector();
  const Quat moved = rotate_spatially(q, d);
  EXPECT_TRUE(test::matrices_near(moved.toRotationMatrix(),
                                  Eigen::AngleAxisd(0.3, d.normalized()) * q.toRotationMatrix(),
                                  1e-14));
  EXPECT_TRUE(test::matrices_near(rotation_difference(moved, q), d, 1e-14));
}

}  // namespace
}  // namespace filosim
