// Degenerate and interpenetrating pairs (contact.h's conventions): parallel segments, a segment in
// a triangle's plane, touching at a vertex, zero gaps; crossing axes, intersecting triangles, a
// capsule inside a body or through its surface. Closed forms where there are any; where the
// penetration depth is defined by "how far b must move along n until the pair only touches",
// that is checked by moving b with the oracle.
#include <gtest/gtest.h>

#include "collision/internal/exact_pairs.h"
#include "collision/internal/gjk_pairs.h"
#include "collision/proximity_layer.h"
#include "oracle.h"
#include "test_shapes.h"

namespace filosim {
namespace {

double gap(const PairGeometry& g, double radii) {
  return g.normal.dot(g.point_b - g.point_a) - radii;
}

TriangleVertices translated(const TriangleVertices& t, const Vec3& d) {
  return {t[0] + d, t[1] + d, t[2] + d};
}

TEST(Degenerate, ParallelSegmentsApartAndOnOneLine) {
  const Capsule a{{Vec3(0, 0, 0), Vec3(1, 0, 0)}, 0.1};
  const Capsule b{{Vec3(0.3, 0.25, 0), Vec3(1.6, 0.25, 0)}, 0.05};
  const PairGeometry g = capsule_pair(a, b);
  EXPECT_NEAR(gap(g, 0.15), 0.25 - 0.15, 1e-15);
  EXPECT_LT((g.normal - Vec3::UnitY()).norm(), 1e-15);
  // Overlapping collinear axes: any direction across the axis separates by r_a + r_b.
  const Capsule c{{Vec3(0.5, 0, 0), Vec3(2, 0, 0)}, 0.05};
  const PairGeometry h = capsule_pair(a, c);
  EXPECT_NEAR(gap(h, 0.15), -0.15, 1e-15);
  EXPECT_NEAR(h.normal.dot(Vec3::UnitX()), 0.0, 1e-15);
  EXPECT_NEAR(h.normal.norm(), 1.0, 1e-15);
}

TEST(Degenerate, CrossingAxesSeparateAlongTheirCommonPerpendicular) {
  const Capsule a{{Vec3(-1, 0, 0), Vec3(1, 0, 0)}, 0.1};
  const Capsule b{{Vec3(0, -1, -0.2), Vec3(0, 1, 0.2)}, 0.15};  // crosses a's axis at x = 0
  const PairGeometry g = capsule_pair(a, b);
  EXPECT_NEAR(gap(g, 0.25), -0.25, 1e-15);
  const Vec3 perpendicular = Vec3(1, 0, 0).cross(Vec3(0, 2, 0.4)).normalized();
  EXPECT_NEAR(std::abs(g.normal.dot(perpendicular)), 1.0, 1e-15);
  EXPECT_GT(g.normal.z(), 0.0);  // the side fixed by the largest component
}

TEST(Degenerate, SegmentInTheTrianglesPlane) {
  const TriangleVertices t{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)};
  GjkQuery gjk;
  // Beside the edge x + y = 2, in the plane, 0.2 away from it.
  const Vec3 off = Vec3(1, 1, 0) + 0.2 * Vec3(1, 1, 0).normalized();
  const Capsule beside{{off - Vec3(-0.5, 0.5, 0), off + Vec3(-0.5, 0.5, 0)}, 0.1};
  const auto g = capsule_triangle(gjk, beside, t, 0.3);
  ASSERT_TRUE(g);
  EXPECT_NEAR(gap(*g, 0.1), 0.1, 1e-12);
  EXPECT_LT((g->normal + Vec3(1, 1, 0).normalized()).norm(), 1e-9);  // from capsule to edge
  EXPECT_FALSE(g->used_epa);
  // Lying on the triangle: the axis is in the surface, half the capsule inside.
  const Capsule on{{Vec3(0.3, 0.5, 0), Vec3(0.9, 0.5, 0)}, 0.1};
  const auto h = capsule_triangle(gjk, on, t, 0.3);
  ASSERT_TRUE(h);
  EXPECT_TRUE(h->used_epa);
  EXPECT_NEAR(gap(*h, 0.1), -0.1, 1e-9);
  EXPECT_LT((h->normal + Vec3::UnitZ()).norm(), 1e-9);  // the capsule goes out along +z
}

TEST(Degenerate, TouchingAtAVertexAndZeroGaps) {
  const TriangleVertices a{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  // b's vertex on a's vertex, b above and facing down (its normal −z-ish, towards a).
  const TriangleVertices b{Vec3(0, 0, 0), Vec3(-1, -0.5, 1), Vec3(-0.5, 1, 1)};
  ASSERT_LT(outward_normal(b).z(), 0.0);
  const PairGeometry g = triangle_pair(a, b, 0.3).value();
  EXPECT_NEAR(gap(g, 0.0), 0.0, 1e-15);
  EXPECT_GT(g.normal.dot(outward_normal(a)), 0.0);
  EXPECT_LT(g.normal.dot(outward_normal(b)), 0.0);
  // b's vertex on a's face interior.
  const PairGeometry h = triangle_pair(a, translated(b, Vec3(0.25, 0.25, 0)), 0.3).value();
  EXPECT_NEAR(gap(h, 0.0), 0.0, 1e-15);
  EXPECT_NEAR(h.weights_a.sum(), 1.0, 1e-15);
  // A capsule resting on a face at exactly zero gap, through GJK.
  GjkQuery gjk;
  const Capsule c{{Vec3(0.2, 0.2, 0.1), Vec3(0.5, 0.3, 0.1)}, 0.1};
  const auto k = capsule_triangle(gjk, c, a, 0.3);
  ASSERT_TRUE(k);
  EXPECT_NEAR(gap(*k, 0.1), 0.0, 1e-12);
  EXPECT_LT((k->normal + Vec3::UnitZ()).norm(), 1e-9);
}

TEST(Degenerate, IntersectingTrianglesSeparateByTheirDepthAlongN) {
  const TriangleVertices a{Vec3(-1, -1, 0), Vec3(2, -1, 0), Vec3(-1, 2, 0)};
  // A triangle of another body coming down at a slant, one corner 0.1 through a.
  const TriangleVertices b{Vec3(0.2, 0.3, -0.1), Vec3(0.2, 1.3, 0.6), Vec3(1.1, 0.3, 0.9)};
  ASSERT_LT(outward_normal(b).z(), 0.0);
  ASSERT_EQ(oracle::triangle_triangle(a, b).distance, 0.0);
  const PairGeometry g = triangle_pair(a, b, 0.3).value();
  const double depth = -gap(g, 0.0);
  EXPECT_GT(depth, 0.0);
  EXPECT_GT(g.normal.dot(outward_normal(a)), 0.0);  // b goes out of a's body
  EXPECT_LT(g.normal.dot(outward_normal(b)), 0.0);  // and a out of b's
  // Moving b along n by the depth makes the pair touch; a little less still intersects.
  EXPECT_NEAR(oracle::triangle_triangle(a, translated(b, (depth + 1e-6) * g.normal)).distance, 0.0,
              2e-6);
  EXPECT_GT(oracle::triangle_triangle(a, translated(b, (depth + 1e-6) * g.normal)).distance, 0.0);
  EXPECT_EQ(oracle::triangle_triangle(a, translated(b, (depth - 1e-6) * g.normal)).distance, 0.0);
}

// A triangle of another body that has passed wholly below a face is pushed out along the
// bisector by its depth along it; beside the face, where the two do not face each other along
// the bisector, the pair is no contact at any distance.
TEST(Degenerate, TriangleBehindAFaceIsPushedOutAlongTheBisector) {
  const TriangleVertices a{Vec3(-1, -1, 0), Vec3(2, -1, 0), Vec3(-1, 2, 0)};
  const TriangleVertices b{Vec3(0, 0, -0.1), Vec3(0, 0.5, -0.2), Vec3(0.5, 0, -0.2)};
  const PairGeometry g = triangle_pair(a, b, 0.3).value();
  const Vec3 n = (outward_normal(a) - outward_normal(b)).normalized();
  EXPECT_LT((g.normal - n).norm(), 1e-14);
  const double depth = -gap(g, 0.0);
  EXPECT_GT(depth, 0.1);
  EXPECT_NEAR(oracle::triangle_triangle(a, translated(b, (depth + 1e-6) * n)).distance, 0.0, 2e-6);
  EXPECT_GT(oracle::triangle_triangle(a, translated(b, (depth + 1e-6) * n)).distance, 0.0);
  EXPECT_EQ(oracle::triangle_triangle(a, translated(b, (depth - 1e-6) * n)).distance, 0.0);
  EXPECT_FALSE(triangle_pair(a, translated(b, Vec3(2.0, 2.0, 0.0)), INFINITY));
}

// Faces parallel and alike have no bisector: they are measured by their closest points as
// disjoint primitives are (contact.h), so one stacked behind the other is inside its body.
TEST(Degenerate, ParallelFacesAlikeKeepTheirClosestPoints) {
  const TriangleVertices a{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  const PairGeometry above = triangle_pair(a, translated(a, Vec3(0.1, 0.1, 0.2)), 0.3).value();
  EXPECT_NEAR(gap(above, 0.0), -0.2, 1e-14);  // a lies behind the upper face
  EXPECT_LT((above.normal + Vec3::UnitZ()).norm(), 1e-12);
  const PairGeometry beside = triangle_pair(a, translated(a, Vec3(1.1, 0, 0.05)), 0.3).value();
  EXPECT_NEAR(gap(beside, 0.0), std::hypot(0.1, 0.05), 1e-14);
  EXPECT_FALSE(triangle_pair(a, translated(a, Vec3(0, 0, 0.5)), 0.3));  // beyond the alarm
}

// A capsule of another cell inside a body, near its surface, and crossing it.
class CapsuleAndBody : public ::testing::Test {
 protected:
  const test::TestBody body = test::ellipsoid_body(3, Vec3(3, 3, 3), Vec3::Zero());
  CollisionClasses classes{false, true, false, false, false};

  std::vector<Contact> contacts_with(const Mat3X& chain) {
    ProximityLayer layer({0.3, classes});
    layer.add_body(1, body.surface, body.positions);
    layer.add_chain(2, 0.1, chain);
    return layer.detect();
  }
  Vec3 outward(const Contact& c) const {
    const auto& t = body.surface.triangles;
    const int f = c.a.primitive;
    return outward_normal(
        {body.positions.col(t(0, f)), body.positions.col(t(1, f)), body.positions.col(t(2, f))});
  }
};

TEST_F(CapsuleAndBody, InsideNearTheSurfaceIsPushedOut) {
  // The body's top is at z ≈ 3; the axis runs 0.2 below it, entirely inside.
  const Mat3X chain = test::straight_chain(Vec3(-0.3, 0, 2.8), Vec3::UnitX(), 3, 0.2);
  const auto contacts = contacts_with(chain);
  ASSERT_FALSE(contacts.empty());
  double deepest = 0.0;
  for (const Contact& c : contacts) {
    EXPECT_FALSE(c.used_epa);
    if (c.gap_um < 0.0) {
      EXPECT_GT(c.normal.dot(outward(c)), 0.9);  // b, the capsule, goes out
    }
    deepest = std::min(deepest, c.gap_um);
  }
  // Directly under the faces the axis is ~0.2 deep (less where the faces are below the sphere),
  // so the deepest gap is about −(0.2 + r).
  EXPECT_NEAR(deepest, -0.3, 0.02);
}

TEST_F(CapsuleAndBody, CrossingTheSurfaceUsesEpaAndPushesOut) {
  // One segment through the surface, mostly outside (EPA's minimal way out is outwards) and
  // mostly inside (EPA's minimal way out is inwards, the outward depth replaces it): both
  // must go out.
  for (const double depth_of_tip : {0.15, 0.9}) {
    const Mat3X chain =
        test::straight_chain(Vec3(0.05, 0.05, 3.0 - depth_of_tip), Vec3::UnitZ(), 1, 1.0);
    const auto contacts = contacts_with(chain);
    int crossing = 0;
    for (const Contact& c : contacts) {
      if (!c.used_epa) continue;
      ++crossing;
      EXPECT_LT(c.gap_um, -0.1);
      EXPECT_GT(c.normal.dot(outward(c)), 0.5) << "depth " << depth_of_tip;
      // Going out takes at least the axis's depth plus the radius.
      EXPECT_LT(c.gap_um, -(depth_of_tip - 0.05) - 0.1) << "depth " << depth_of_tip;
    }
    EXPECT_GT(crossing, 0) << "depth " << depth_of_tip;
  }
}

}  // namespace
}  // namespace filosim
