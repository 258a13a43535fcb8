// Rest centrelines against the closed forms of arcs and helices, and the twist-free frames.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/centerline.h"

namespace filosim {
namespace {

double angle(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

double total_turning(const Mat3X& tangents) {
  double sum = 0.0;
  for (Eigen::Index i = 1; i < tangents.cols(); ++i)
    sum += angle(tangents.col(i - 1), tangents.col(i));
  return sum;
}

TEST(Centerline, PlanarArcIsACircleOfTheRightLengthAndTurning) {
  const Vec3 root(1, 2, 3), t0 = Vec3(1, 1, 0).normalized(), n0 = Vec3(0, 0, 1);
  CenterlineShape shape{2.0, std::numbers::pi / 3, 0.0, 0.25};
  const Centerline c = constant_curvature_centerline(root, t0, n0, shape);
  ASSERT_EQ(c.positions.cols(), 9);  // 2 µm / 0.25 µm = 8 segments
  EXPECT_EQ(c.positions.col(0), root);
  // Circle of radius R = L / bend about the centre root + R n0, in the plane of t0 and n0.
  const double r = 2.0 / (std::numbers::pi / 3);
  const Vec3 centre = root + r * n0;
  for (Eigen::Index i = 0; i < c.positions.cols(); ++i) {
    EXPECT_NEAR((c.positions.col(i) - centre).norm(), r, 1e-12);
    EXPECT_NEAR((c.positions.col(i) - root).dot(t0.cross(n0)), 0.0, 1e-12);
    EXPECT_NEAR(c.tangents.col(i).dot(c.positions.col(i) - centre), 0.0, 1e-12);
    // Equal spacing along the arc: chord 2R sin(Δs / 2R).
    if (i > 0) {
      EXPECT_NEAR((c.positions.col(i) - c.positions.col(i - 1)).norm(),
                  2 * r * std::sin(0.25 / (2 * r)), 1e-12);
    }
  }
  EXPECT_NEAR(angle(c.tangents.col(0), c.tangents.col(8)), std::numbers::pi / 3, 1e-12);
  EXPECT_NEAR(total_turning(c.tangents), std::numbers::pi / 3, 1e-12);
  EXPECT_NEAR(c.tangents.col(0).dot(t0), 1.0, 1e-15);
}

TEST(Centerline, HelixHasConstantCurvatureTorsionAndTurning) {
  const double length = 2.5, bend = 0.7, tau = 0.2;
  const Vec3 t0 = Vec3::UnitZ(), n0 = Vec3::UnitX();
  const Centerline c =
      constant_curvature_centerline(Vec3::Zero(), t0, n0, {length, bend, tau, 0.01});
  const double kappa = bend / length, omega = std::hypot(kappa, tau);
  // Helix about the axis a = (τ t0 + κ b0)/ω: distance to the axis κ/ω², advance per length τ/ω.
  const Vec3 axis = (tau * t0 + kappa * t0.cross(n0)) / omega;
  const Vec3 axis_point = n0 * kappa / (omega * omega);
  for (Eigen::Index i = 0; i < c.positions.cols(); ++i) {
    const double s = length * static_cast<double>(i) / static_cast<double>(c.positions.cols() - 1);
    const Vec3 d = c.positions.col(i) - axis_point;
    EXPECT_NEAR((d - d.dot(axis) * axis).norm(), kappa / (omega * omega), 1e-12);
    EXPECT_NEAR(c.positions.col(i).dot(axis), s * tau / omega, 1e-12);
    EXPECT_NEAR(c.tangents.col(i).dot(axis), tau / omega, 1e-12);
  }
  // The summed turning of the node tangents approaches ∫κ ds = bend as the nodes get denser.
  EXPECT_NEAR(total_turning(c.tangents), bend, 1e-4);
  // Chords sum to the arc length as the spacing shrinks.
  double chords = 0.0;
  for (Eigen::Index i = 1; i < c.positions.cols(); ++i)
    chords += (c.positions.col(i) - c.positions.col(i - 1)).norm();
  EXPECT_NEAR(chords, length, 1e-5);
}

TEST(Centerline, StraightWhenUnbentAndAtLeastOneSegment) {
  const Centerline c = constant_curvature_centerline(Vec3::Zero(), Vec3::UnitY(), Vec3::UnitX(),
                                                     {0.1, 0.0, 0.0, 0.25});
  ASSERT_EQ(c.positions.cols(), 2);
  EXPECT_LT((c.positions.col(1) - Vec3(0, 0.1, 0)).norm(), 1e-15);
}

TEST(Centerline, FramesAreOrthonormalTangentAlignedAndTwistFree) {
  const Vec3 t0 = Vec3(0, 1, 1).normalized();
  const Vec3 n0 = any_perpendicular(t0);
  const Centerline c = constant_curvature_centerline(Vec3::Zero(), t0, n0, {2.0, 1.0, 0.4, 0.25});
  const auto frames = parallel_transport_frames(c.tangents, n0);
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(c.tangents.cols()));
  EXPECT_LT((frames[0].toRotationMatrix().col(1) - n0).norm(), 1e-14);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Mat3 r = frames[i].toRotationMatrix();
    EXPECT_LT((r.transpose() * r - Mat3::Identity()).norm(), 1e-13);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-13);
    EXPECT_LT((r.col(0) - c.tangents.col(static_cast<Eigen::Index>(i))).norm(), 1e-12);
    if (i == 0) continue;
    // No twist: the relative rotation from frame i−1 to i has no component about the local x.
    const Eigen::AngleAxisd rel(frames[i - 1].conjugate() * frames[i]);
    EXPECT_LT(std::abs((rel.angle() * rel.axis()).x()), 1e-12);
    EXPECT_GT(rel.angle(), 0.0);
  }
}

}  // namespace
}  // namespace filosim
