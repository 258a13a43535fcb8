// Which contacts become rows: each triangle's nearest body–body pair (sim/contact_reduction.h)
// and the pairs carried through the free motion (sim/persisting_contacts.h).
#include <gtest/gtest.h>

#include <algorithm>

#include "geometry/build_geometry.h"
#include "geometry/closest_points.h"
#include "sim/bisector_contacts.h"
#include "sim/contact_reduction.h"
#include "sim/mechanical_model.h"
#include "sim/persisting_contacts.h"
#include "sim_fixtures.h"

namespace filosim {
namespace {

ContactSide side(int component, int primitive, PrimitiveKind kind) {
  ContactSide s;
  s.component = component;
  s.primitive = primitive;
  s.kind = kind;
  s.node_count = kind == PrimitiveKind::triangle ? 3 : kind == PrimitiveKind::segment ? 2 : 0;
  return s;
}

Contact triangles(int ta, int tb, double gap) {
  Contact c;
  c.a = side(0, ta, PrimitiveKind::triangle);
  c.b = side(1, tb, PrimitiveKind::triangle);
  c.gap_um = gap;
  return c;
}

TEST(ContactReduction, EachTriangleKeepsItsNearestPairAndOtherKindsStay) {
  Contact capsule;
  capsule.a = side(0, 7, PrimitiveKind::triangle);
  capsule.b = side(2, 0, PrimitiveKind::segment);
  capsule.gap_um = 0.5;
  std::vector<Contact> contacts = {
      triangles(0, 0, 0.10),  // a0's nearest is a0-b1; b0's nearest is a1-b0: dropped
      triangles(0, 1, 0.05),  // nearest of a0 (and of b1)
      capsule,                // not a triangle pair: kept
      triangles(1, 0, 0.02),  // nearest of a1 and b0
      triangles(1, 1, 0.08),  // neither's nearest: dropped
      triangles(2, 2, -0.3),  // alone: kept
  };
  keep_nearest_triangle_pairs(contacts);
  ASSERT_EQ(contacts.size(), 4u);
  EXPECT_EQ(contacts[0].a.primitive, 0);
  EXPECT_EQ(contacts[0].b.primitive, 1);
  EXPECT_EQ(contacts[1].b.kind, PrimitiveKind::segment);
  EXPECT_EQ(contacts[2].a.primitive, 1);
  EXPECT_EQ(contacts[2].b.primitive, 0);
  EXPECT_EQ(contacts[3].gap_um, -0.3);
}

TEST(ContactReduction, AnEmptyOrTrianglelessListIsUnchanged) {
  std::vector<Contact> none;
  keep_nearest_triangle_pairs(none);
  EXPECT_TRUE(none.empty());
  Contact wall;
  wall.a = side(0, 3, PrimitiveKind::triangle);
  wall.b = side(5, 0, PrimitiveKind::obstacle);
  std::vector<Contact> one = {wall, wall};
  keep_nearest_triangle_pairs(one);
  EXPECT_EQ(one.size(), 2u);
}

// A held pair of triangles of two spheres, its points stale: it is added with its points and
// gap at the model's positions; a pair detection found again is not added twice.
TEST(PersistingContacts, HeldPairsMoveToTheCurrentPositionsAndAreNotDoubled) {
  const Scene scene = test::validation_scene("two_spheres_contact.toml");
  const Geometry geometry = build_geometry(scene);
  const MechanicalModel model(scene, geometry);
  const auto& ta = geometry.cells[0].surface.triangles;
  const auto& tb = geometry.cells[1].surface.triangles;
  Contact held = triangles(4, 9, 123.0);
  held.normal = Vec3::UnitX();
  held.a.weights = Vec3(0.2, 0.3, 0.5);
  held.b.weights = Vec3(1.0 / 3, 1.0 / 3, 1.0 / 3);
  for (int i = 0; i < 3; ++i) {
    held.a.nodes[static_cast<std::size_t>(i)] = ta(i, 4);
    held.b.nodes[static_cast<std::size_t>(i)] = tb(i, 9);
  }
  held.a.point_um = held.b.point_um = Vec3(-1e3, 0, 0);
  held.used_epa = true;
  Contact other = triangles(1, 1, 0.2);

  std::vector<Contact> contacts = {other};
  add_persisting_contacts({held, other}, model, contacts);
  ASSERT_EQ(contacts.size(), 2u);
  const Contact& moved = contacts[1];
  const Mat3X& xa = model.body(0).positions();
  const Mat3X& xb = model.body(1).positions();
  const Vec3 pa = 0.2 * xa.col(ta(0, 4)) + 0.3 * xa.col(ta(1, 4)) + 0.5 * xa.col(ta(2, 4));
  const Vec3 pb = (xb.col(tb(0, 9)) + xb.col(tb(1, 9)) + xb.col(tb(2, 9))) / 3;
  EXPECT_LT((moved.a.point_um - pa).norm(), 1e-12);
  EXPECT_LT((moved.b.point_um - pb).norm(), 1e-12);
  EXPECT_NEAR(moved.gap_um, pb.x() - pa.x(), 1e-12);
  EXPECT_FALSE(moved.used_epa);
  EXPECT_EQ(moved.a.primitive, 4);
  EXPECT_EQ(moved.b.primitive, 9);
}

// The triangle of body `cell`'s surface whose centroid is furthest along `direction`.
int extreme_triangle(const Geometry& g, const MechanicalModel& model, int cell,
                     const Vec3& direction) {
  const auto& t = g.cells[static_cast<std::size_t>(cell)].surface.triangles;
  const Mat3X& x = model.body(cell).positions();
  int best = 0;
  double best_value = -INFINITY;
  for (Eigen::Index k = 0; k < t.cols(); ++k) {
    const double v = direction.dot(x.col(t(0, k)) + x.col(t(1, k)) + x.col(t(2, k)));
    if (v > best_value) {
      best_value = v;
      best = static_cast<int>(k);
    }
  }
  return best;
}

Contact triangle_contact(const Geometry& g, int ta, int tb) {
  Contact c = triangles(ta, tb, 0.0);
  for (int i = 0; i < 3; ++i) {
    c.a.nodes[static_cast<std::size_t>(i)] = g.cells[0].surface.triangles(i, ta);
    c.b.nodes[static_cast<std::size_t>(i)] = g.cells[1].surface.triangles(i, tb);
  }
  return c;
}

// Two spheres side by side along x: the pole triangles facing each other get the bisector of
// their outward normals and the gap between their facing points along it, which is at least
// their distance; a pair whose triangles do not face each other along the bisector is dropped;
// a capsule contact is untouched.
TEST(BisectorContacts, FacingTrianglesGetTheGapAlongTheBisectorOthersAreDropped) {
  const Scene scene = test::validation_scene("two_spheres_contact.toml");
  const Geometry geometry = build_geometry(scene);
  const MechanicalModel model(scene, geometry);
  const int pole_a = extreme_triangle(geometry, model, 0, Vec3::UnitX());
  const int pole_b = extreme_triangle(geometry, model, 1, -Vec3::UnitX());
  const int top_b = extreme_triangle(geometry, model, 1, Vec3::UnitY());
  Contact other;
  other.a = side(0, 3, PrimitiveKind::triangle);
  other.b = side(2, 0, PrimitiveKind::segment);
  other.gap_um = 0.7;
  std::vector<Contact> contacts = {triangle_contact(geometry, pole_a, pole_b), other,
                                   triangle_contact(geometry, pole_a, top_b)};
  put_body_pairs_along_bisector(contacts, model);
  ASSERT_EQ(contacts.size(), 2u);
  const Contact& c = contacts[0];
  const Mat3X& xa = model.body(0).positions();
  const Mat3X& xb = model.body(1).positions();
  const auto& ta = geometry.cells[0].surface.triangles;
  const auto& tb = geometry.cells[1].surface.triangles;
  const Vec3 na = (xa.col(ta(1, pole_a)) - xa.col(ta(0, pole_a)))
                      .cross(xa.col(ta(2, pole_a)) - xa.col(ta(0, pole_a)))
                      .normalized();
  const Vec3 nb = (xb.col(tb(1, pole_b)) - xb.col(tb(0, pole_b)))
                      .cross(xb.col(tb(2, pole_b)) - xb.col(tb(0, pole_b)))
                      .normalized();
  EXPECT_LT((c.normal - (na - nb).normalized()).norm(), 1e-12);
  Vec3 pa = Vec3::Zero(), pb = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    pa += c.a.weights[i] * xa.col(ta(i, pole_a));
    pb += c.b.weights[i] * xb.col(tb(i, pole_b));
  }
  EXPECT_LT((pa - c.a.point_um).norm(), 1e-12);
  EXPECT_LT((pb - c.b.point_um).norm(), 1e-12);
  EXPECT_NEAR(c.gap_um, c.normal.dot(pb - pa), 1e-12);
  // The facing points lie on a line along n: p_b − p_a is parallel to it.
  EXPECT_LT((pb - pa - c.gap_um * c.normal).norm(), 1e-9);
  const auto closest = closest_triangle_triangle(xa.col(ta(0, pole_a)), xa.col(ta(1, pole_a)),
                                                 xa.col(ta(2, pole_a)), xb.col(tb(0, pole_b)),
                                                 xb.col(tb(1, pole_b)), xb.col(tb(2, pole_b)));
  const double distance = closest.distance;
  EXPECT_GE(c.gap_um, distance - 1e-12);
  EXPECT_GT(c.gap_um, 0.0);
  EXPECT_EQ(contacts[1].b.kind, PrimitiveKind::segment);
  EXPECT_EQ(contacts[1].gap_um, 0.7);
}

}  // namespace
}  // namespace filosim
