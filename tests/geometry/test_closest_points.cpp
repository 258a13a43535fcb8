// The closed forms against independent oracles: the routine's points lie on the primitives
// (so its distance bounds the true one from above) and an oracle finds nothing closer. The
// oracles minimise the distance from a point moving along the first segment to the other
// primitive, a convex function of the segment parameter, by ternary search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/random.h"
#include "geometry/closest_points.h"

namespace filosim {
namespace {

Vec3 random_point(RandomStream& r, double scale = 1.0) {
  return Vec3(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)) * scale;
}

Vec3 on_triangle(double u, double v, const Vec3& a, const Vec3& b, const Vec3& c) {
  return (1 - u - v) * a + u * b + v * c;
}

// Minimum over s in [0, 1] of a convex function of s.
template <class F>
double ternary_minimum(const F& f) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (f(m1) <= f(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))});
}

double point_segment_distance(const Vec3& p, const Vec3& b0, const Vec3& b1) {
  const Vec3 d = b1 - b0;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - b0).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (b0 + t * d)).norm();
}

double oracle_segment_segment(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  return ternary_minimum(
      [&](double s) { return point_segment_distance(a0 + s * (a1 - a0), b0, b1); });
}

TEST(ClosestPoints, SegmentSegmentMatchesBruteForce) {
  RandomStream r = RandomStream(11).child("segseg");
  for (int trial = 0; trial < 60; ++trial) {
    const Vec3 a0 = random_point(r), a1 = random_point(r), b0 = random_point(r);
    Vec3 b1 = random_point(r);
    if (trial % 10 == 0) b1 = b0 + (a1 - a0) * 0.7;  // parallel
    if (trial % 10 == 1) b1 = b0;                    // a point
    const auto c = closest_segment_segment(a0, a1, b0, b1);
    ASSERT_GE(c.s, 0.0);
    ASSERT_LE(c.s, 1.0);
    ASSERT_GE(c.t, 0.0);
    ASSERT_LE(c.t, 1.0);
    EXPECT_NEAR((c.p - (a0 + c.s * (a1 - a0))).norm(), 0.0, 1e-14);
    EXPECT_NEAR((c.q - (b0 + c.t * (b1 - b0))).norm(), 0.0, 1e-14);
    const double oracle = oracle_segment_segment(a0, a1, b0, b1);
    EXPECT_NEAR(c.distance, oracle, 1e-12);
  }
}

TEST(ClosestPoints, PointTriangleMatchesBruteForceInEveryRegion) {
  RandomStream r = RandomStream(12).child("pt");
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0.3, 0.9, 0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 p = random_point(r, 2.0);
    const auto cp = closest_point_triangle(p, a, b, c);
    EXPECT_NEAR(cp.barycentric.sum(), 1.0, 1e-14);
    EXPECT_GE(cp.barycentric.minCoeff(), -1e-15);
    double best = std::numeric_limits<double>::infinity();
    const int n = 300;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
        best = std::min(best, (p - on_triangle(double(i) / n, double(j) / n, a, b, c)).norm());
    EXPECT_LE(cp.distance, best + 1e-12);
    EXPECT_GE(cp.distance, best - 1e-4);
  }
}

TEST(ClosestPoints, SegmentThroughTriangleHasZeroDistance) {
  const Vec3 t0(0, 0, 0), t1(1, 0, 0), t2(0, 1, 0);
  const auto c = closest_segment_triangle(Vec3(0.2, 0.2, -1), Vec3(0.2, 0.2, 1), t0, t1, t2);
  EXPECT_EQ(c.distance, 0.0);
  EXPECT_NEAR(c.s, 0.5, 1e-15);
  EXPECT_NEAR((c.q - Vec3(0.2, 0.2, 0)).norm(), 0.0, 1e-15);
  // In the triangle's plane and crossing it: the edges find the contact.
  const auto in_plane = closest_segment_triangle(Vec3(-1, 0.3, 0), Vec3(2, 0.3, 0), t0, t1, t2);
  EXPECT_NEAR(in_plane.distance, 0.0, 1e-15);
}

TEST(ClosestPoints, SegmentTriangleMatchesBruteForce) {
  RandomStream r = RandomStream(13).child("st");
  for (int trial = 0; trial < 40; ++trial) {
    const Vec3 a0 = random_point(r), a1 = random_point(r);
    const Vec3 t0 = random_point(r), t1 = random_point(r), t2 = random_point(r);
    const auto c = closest_segment_triangle(a0, a1, t0, t1, t2);
    EXPECT_NEAR(
        (c.q - (c.barycentric[0] * t0 + c.barycentric[1] * t1 + c.barycentric[2] * t2)).norm(), 0.0,
        1e-14);
    const double oracle = ternary_minimum(
        [&](double s) { return closest_point_triangle(a0 + s * (a1 - a0), t0, t1, t2).distance; });
    EXPECT_NEAR(c.distance, oracle, 1e-12);
  }
}

TEST(ClosestPoints, TriangleTriangleSeparatedAndIntersecting) {
  const Vec3 a0(0, 0, 0), a1(1, 0, 0), a2(0, 1, 0);
  // Parallel, 0.5 above.
  const auto above = closest_triangle_triangle(a0, a1, a2, Vec3(0.1, 0.1, 0.5), Vec3(0.6, 0.1, 0.5),
                                               Vec3(0.1, 0.6, 0.5));
  EXPECT_NEAR(above.distance, 0.5, 1e-15);
  // Piercing.
  const auto pierce = closest_triangle_triangle(a0, a1, a2, Vec3(0.2, 0.2, -1), Vec3(0.3, 0.2, 1),
                                                Vec3(0.2, 0.3, 1));
  EXPECT_EQ(pierce.distance, 0.0);
  // Edge against edge, crossed, 0.25 apart.
  const auto edges = closest_triangle_triangle(a0, a1, a2, Vec3(0.5, -0.5, 0.25),
                                               Vec3(0.5, 0.8, 0.25), Vec3(2, 0, 3));
  EXPECT_NEAR(edges.distance, 0.25, 1e-14);
  EXPECT_NEAR((edges.p - (edges.barycentric_a[0] * a0 + edges.barycentric_a[1] * a1 +
                          edges.barycentric_a[2] * a2))
                  .norm(),
              0.0, 1e-14);
}

}  // namespace
}  // namespace filosim
