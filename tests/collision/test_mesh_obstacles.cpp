// Mesh obstacles hold (issue 22): a primitive pressed into a triangle-mesh obstacle gets rows
// that push it out, whatever the faces under it and however finely the sides are split.
// Expected gaps are closed forms of the box the mesh describes: the height above its top, the
// distance from its edge. Before the fix, the faces beside a pressed point (their closest point
// on the shared edge) gave rows pulling it in, and a sphere pushed 1.1 µm into an OBJ box blew
// up at the first contact.
#include <gtest/gtest.h>

#include <btBulletCollisionCommon.h>

#include <cmath>
#include <functional>
#include <map>

#include "box_mesh.h"
#include "collision/proximity_layer.h"
#include "test_shapes.h"

namespace filosim {
namespace {

constexpr double kAlarm = 0.3;
// The box's top is z = 0; its sides are 3 µm from the origin, its bottom 2 µm below.
const Vec3 kLo(-3, -3, -2), kHi(3, 3, 0);

struct MeshCase {
  std::string format;
  int divisions;  ///< n × n squares per side
};

std::string name(const MeshCase& m) { return m.format + "_" + std::to_string(m.divisions); }
void PrintTo(const MeshCase& m, std::ostream* os) { *os << name(m); }

ObstacleSpec mesh_spec(const MeshCase& m) {
  const std::string file = ::testing::TempDir() + "filosim_mesh_obstacle_" + name(m) +
                           (m.format == "obj" ? ".obj" : ".stl");
  test::write_mesh_file(file, m.format, test::box_surface(kLo, kHi, m.divisions));
  ObstacleSpec spec;
  spec.shape = ObstacleShape::mesh;
  spec.file = file;
  return spec;
}

class MeshObstacle : public ::testing::TestWithParam<MeshCase> {};

// A body sunk 0.05 µm into the top, over the diagonal that splits the coarse top in two and
// over many edges and vertices of the finer ones: every triangle within the alarm distance of
// the top gets one row, straight down into the obstacle, with its lowest vertex's height as
// the gap; nothing pushes sideways or pulls in. `add` adds the obstacle to the layer.
void expect_one_row_straight_out(const std::function<void(ProximityLayer&)>& add) {
  const test::TestBody body =
      test::ellipsoid_body(3, Vec3(1.2, 1.0, 0.8), Vec3(0.1, 0.07, 0.8 - 0.05));
  ProximityLayer layer({kAlarm, {false, false, false, false, true}});
  const int id = layer.add_body(1, body.surface, body.positions);
  add(layer);
  std::map<int, const Contact*> of_triangle;
  for (const Contact& c : layer.detect()) {
    ASSERT_EQ(c.a.component, id);
    EXPECT_TRUE(of_triangle.emplace(c.a.primitive, &c).second)
        << "triangle " << c.a.primitive << " has a second row";
  }
  const auto& f = body.surface.triangles;
  int near = 0, sunk = 0;
  for (int t = 0; t < f.cols(); ++t) {
    const double lowest = std::min(
        {body.positions(2, f(0, t)), body.positions(2, f(1, t)), body.positions(2, f(2, t))});
    const auto it = of_triangle.find(t);
    if (!(lowest < kAlarm)) {
      EXPECT_EQ(it, of_triangle.end()) << "triangle " << t << " at " << lowest;
      continue;
    }
    ASSERT_NE(it, of_triangle.end()) << "triangle " << t << " at " << lowest;
    EXPECT_LT((it->second->normal - Vec3(0, 0, -1)).norm(), 1e-12) << "triangle " << t;
    EXPECT_NEAR(it->second->gap_um, lowest, 1e-12) << "triangle " << t;
    ++near;
    sunk += lowest < 0.0;
  }
  EXPECT_GT(sunk, 3);
  EXPECT_GT(near, 20);
}

TEST_P(MeshObstacle, EachBodyTriangleOverAFlatSideGetsOneRowStraightOut) {
  expect_one_row_straight_out(
      [](ProximityLayer& layer) { layer.add_obstacle(mesh_spec(GetParam())); });
}

// The same faces as a Bullet user's own btBvhTriangleMeshShape: the same rows.
TEST(MeshObstacleOfABulletUser, EachBodyTriangleOverAFlatSideGetsOneRowStraightOut) {
  btTriangleMesh mesh;
  for (const test::Face& f : test::box_surface(kLo, kHi, 9)) {
    mesh.addTriangle(btVector3(f[0].x(), f[0].y(), f[0].z()),
                     btVector3(f[1].x(), f[1].y(), f[1].z()),
                     btVector3(f[2].x(), f[2].y(), f[2].z()));
  }
  btBvhTriangleMeshShape shape(&mesh, true);
  btCollisionObject object;
  object.setCollisionShape(&shape);
  expect_one_row_straight_out([&](ProximityLayer& layer) { layer.add_collision_object(object); });
}

// A capsule lying along the top's +x edge, outside the box in the 45° wedge between the top
// and the side, its axis 0.2 µm from the edge (over neither face): its round meets the edge.
// Each segment's nearest row has gap 0.2 − r along the diagonal; faces that touch the edge only
// at a vertex (finer meshes) add rows from that vertex, farther, none closer than the edge and
// none pushing towards the box. A capsule lying flat over the top, across the inner edges of
// the finer meshes, gets rows straight down only, at its height − r.
TEST_P(MeshObstacle, ACapsuleMeetsAConvexEdgeWithItsRoundAndAFlatSideStraight) {
  const double r = 0.15, off = 0.2 / std::sqrt(2.0);
  const Mat3X beside = test::straight_chain(Vec3(3 + off, -1.3, off), Vec3::UnitY(), 8, 0.3);
  const Mat3X over =
      test::straight_chain(Vec3(-1.7, -1.1, 0.25), Vec3(1, 0.8, 0).normalized(), 10, 0.3);
  ProximityLayer layer({kAlarm, {false, false, false, false, true}});
  const int edge_chain = layer.add_chain(1, r, beside);
  const int flat_chain = layer.add_chain(2, r, over);
  layer.add_obstacle(mesh_spec(GetParam()));
  const Vec3 diagonal = -Vec3(1, 0, 1).normalized();
  std::map<int, const Contact*> nearest;  // per segment beside the edge
  int flat = 0;
  for (const Contact& c : layer.detect()) {
    if (c.a.component == edge_chain) {
      EXPECT_GT(c.gap_um, 0.2 - r - 1e-12) << "segment " << c.a.primitive;
      EXPECT_GT(c.normal.dot(diagonal), 0.0) << "segment " << c.a.primitive;
      const Contact*& n = nearest[c.a.primitive];
      if (!n || c.gap_um < n->gap_um) n = &c;
    } else {
      ASSERT_EQ(c.a.component, flat_chain);
      EXPECT_NEAR(c.gap_um, 0.25 - r, 1e-12) << "segment " << c.a.primitive;
      EXPECT_LT((c.normal - Vec3(0, 0, -1)).norm(), 1e-12) << "segment " << c.a.primitive;
      ++flat;
    }
  }
  ASSERT_EQ(nearest.size(), 8u);  // every segment
  for (const auto& [segment, c] : nearest) {
    EXPECT_NEAR(c->gap_um, 0.2 - r, 1e-12) << "segment " << segment;
    EXPECT_LT((c->normal - diagonal).norm(), 1e-9) << "segment " << segment;
  }
  EXPECT_GE(flat, 10);
}

// A filopodium's segment driven through the top: pushed out by the depth of its lowest axis
// point plus its radius, straight up.
TEST_P(MeshObstacle, ACapsuleThroughAFaceIsPushedOutByItsDepth) {
  const double r = 0.1;
  Mat3X axis(3, 2);
  axis.col(0) = Vec3(0.3, 0.2, 0.1);
  axis.col(1) = Vec3(0.9, 0.5, -0.2);
  ProximityLayer layer({kAlarm, {false, false, false, false, true}});
  layer.add_chain(1, r, axis);
  layer.add_obstacle(mesh_spec(GetParam()));
  const auto& contacts = layer.detect();
  ASSERT_FALSE(contacts.empty());
  double deepest = INFINITY;
  for (const Contact& c : contacts) {
    EXPECT_LT((c.normal - Vec3(0, 0, -1)).norm(), 1e-12);
    deepest = std::min(deepest, c.gap_um);
  }
  EXPECT_NEAR(deepest, -0.2 - r, 1e-12);
}

// A segment just inside the box's +x side (0.005 µm), 0.2 µm under the top edge: it is nearest
// the side, and only the side pushes it out, by its depth there; the top's plane, 0.2 µm above
// it, gives no row (it pushed such points up through the top).
TEST_P(MeshObstacle, APointJustInsideASideIsPushedOutThroughTheSide) {
  const double r = 0.05;
  Mat3X axis(3, 2);
  axis.col(0) = Vec3(3 - 0.005, -0.3, -0.2);
  axis.col(1) = Vec3(3 - 0.005, 0.4, -0.2);
  ProximityLayer layer({kAlarm, {false, false, false, false, true}});
  layer.add_chain(1, r, axis);
  layer.add_obstacle(mesh_spec(GetParam()));
  const auto& contacts = layer.detect();
  ASSERT_FALSE(contacts.empty());
  for (const Contact& c : contacts) {
    EXPECT_LT((c.normal - Vec3(-1, 0, 0)).norm(), 1e-12) << c.gap_um;
    EXPECT_NEAR(c.gap_um, -0.005 - r, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Files, MeshObstacle,
                         ::testing::Values(MeshCase{"obj", 1}, MeshCase{"obj", 9},
                                           MeshCase{"stl-ascii", 1}, MeshCase{"stl-binary", 9}),
                         [](const auto& info) {
                           std::string n = name(info.param);
                           for (char& ch : n) ch = ch == '-' ? '_' : ch;
                           return n;
                         });

}  // namespace
}  // namespace filosim
