// The implicit body: the ellipsoid's closed-form radius, the orientation convention, and the
// roughness's bound, smoothness and seeding.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/body_shape.h"

namespace filosim {
namespace {

BodySpec ellipsoid(const Vec3& radii) {
  BodySpec b;
  b.radii_um = radii;
  b.center_um = Vec3(10, -3, 2);
  return b;
}

TEST(BodyShape, SmoothEllipsoidRadiusIsTheClosedForm) {
  const BodySpec spec = ellipsoid(Vec3(7, 5.5, 4));
  const RadialBody body(spec, RandomStream(1));
  EXPECT_NEAR(body.radius(Vec3::UnitX()), 7.0, 1e-12);
  EXPECT_NEAR(body.radius(-Vec3::UnitY()), 5.5, 1e-12);
  EXPECT_NEAR(body.radius(Vec3::UnitZ()), 4.0, 1e-12);
  RandomStream r(2);
  for (int i = 0; i < 100; ++i) {
    const Vec3 u = r.unit_vector();
    const Vec3 p = spec.center_um + body.radius(u) * u;
    const Vec3 q = (p - spec.center_um).cwiseQuotient(spec.radii_um);
    EXPECT_NEAR(q.squaredNorm(), 1.0, 1e-12);  // on x²/a² + y²/b² + z²/c² = 1
    EXPECT_NEAR(body.level(p), 0.0, 1e-12);
  }
  EXPECT_LT(body.level(spec.center_um), 0.0);
  EXPECT_GT(body.level(spec.center_um + Vec3(7.1, 0, 0)), 0.0);
}

TEST(BodyShape, OrientationRotatesAboutXThenYThenZ) {
  const double a = 0.3, b = -0.7, c = 1.1;
  const Mat3 r = body_rotation(Vec3(a, b, c));
  const Mat3 rx = Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix();
  const Mat3 ry = Eigen::AngleAxisd(b, Vec3::UnitY()).toRotationMatrix();
  const Mat3 rz = Eigen::AngleAxisd(c, Vec3::UnitZ()).toRotationMatrix();
  // Applying x first, then y, then z to any vector:
  const Vec3 v(0.2, -1.0, 0.5);
  EXPECT_LT((r * v - rz * (ry * (rx * v))).norm(), 1e-14);
  // A 90° turn about z puts the first semi-axis along world y.
  BodySpec spec = ellipsoid(Vec3(7, 5.5, 4));
  spec.orientation_rad = Vec3(0, 0, std::numbers::pi / 2);
  const RadialBody body(spec, RandomStream(1));
  EXPECT_NEAR(body.radius(Vec3::UnitY()), 7.0, 1e-12);
  EXPECT_NEAR(body.radius(Vec3::UnitX()), 5.5, 1e-12);
}

TEST(BodyShape, RoughnessIsBoundedSmoothAndSeeded) {
  BodySpec spec = ellipsoid(Vec3(7, 5.5, 4));
  spec.roughness_amplitude_um = 0.6;
  const BodySpec smooth_spec = ellipsoid(Vec3(7, 5.5, 4));
  const RadialBody rough(spec, RandomStream(5).child("roughness"));
  const RadialBody same(spec, RandomStream(5).child("roughness"));
  const RadialBody other(spec, RandomStream(6).child("roughness"));
  const RadialBody smooth(smooth_spec, RandomStream(5));
  RandomStream r(7);
  double largest = 0.0, largest_step = 0.0, differs = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 u = r.unit_vector();
    const double d = rough.radius(u) - smooth.radius(u);
    largest = std::max(largest, std::abs(d));
    EXPECT_EQ(rough.radius(u), same.radius(u));
    differs = std::max(differs, std::abs(rough.radius(u) - other.radius(u)));
    // A step of 1e-3 rad moves the surface point by ~7e-3 µm; smooth noise of feature size 3 µm
    // changes the radius by at most a few times amplitude × that / scale.
    const Vec3 w = (u + 1e-3 * r.unit_vector()).normalized();
    largest_step = std::max(largest_step, std::abs(rough.radius(w) - rough.radius(u)));
  }
  EXPECT_LE(largest, 0.6);
  EXPECT_GT(largest, 0.1);  // the roughness is there
  EXPECT_GT(differs, 0.1);  // and depends on the stream
  EXPECT_LT(largest_step, 0.05);
}

TEST(BodyShape, ShapeDoesNotDependOnPlacement) {
  BodySpec a = ellipsoid(Vec3(5, 4, 3));
  a.roughness_amplitude_um = 0.5;
  BodySpec b = a;
  b.center_um += Vec3(20, 7, -4);
  const RadialBody ba(a, RandomStream(9)), bb(b, RandomStream(9));
  RandomStream r(3);
  for (int i = 0; i < 50; ++i) {
    const Vec3 u = r.unit_vector();
    EXPECT_EQ(ba.radius(u), bb.radius(u));
  }
}

}  // namespace
}  // namespace filosim
