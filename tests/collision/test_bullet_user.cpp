// The entry point for Bullet users, through the module's public header only: a caller's own
// btCollisionObject (a convex hull with its own margin, a static triangle mesh) against our
// capsule chains and tet surfaces.
#include <gtest/gtest.h>

#include <btBulletCollisionCommon.h>

#include "collision/proximity_layer.h"
#include "oracle.h"
#include "test_shapes.h"

namespace filosim {
namespace {

TEST(BulletUser, DoublePrecision) { EXPECT_EQ(sizeof(btScalar), 8u); }

class UserObject : public ::testing::Test {
 protected:
  const test::TestBody body = test::ellipsoid_body(2, Vec3(1.5, 1.2, 1.0), Vec3::Zero());
  const Mat3X chain =
      test::straight_chain(Vec3(1.7, -0.6, 0.2), Vec3(0.05, 0.3, -1).normalized(), 11, 0.1);
  const CollisionClasses obstacles_only{false, false, false, false, true};

  // Every contact's gap against `expected(contact)`; returns how many there were.
  template <class Expected>
  int check(ProximityLayer& layer, int object, const Expected& expected) {
    int n = 0;
    for (const Contact& c : layer.detect()) {
      EXPECT_EQ(c.b.component, object);
      EXPECT_EQ(c.pair_class, PairClass::obstacle);
      EXPECT_NEAR(c.gap_um, expected(c), 1e-6);
      ++n;
    }
    return n;
  }
};

TEST_F(UserObject, ConvexHullWithItsOwnMarginFollowsItsTransform) {
  // A tetrahedron under the body, inflated by its 0.05 µm margin as Bullet defines it.
  const std::vector<Vec3> v = {{-1, -1, -0.1}, {1.5, -0.5, -0.1}, {0, 1.5, -0.1}, {0.2, 0.1, -1.5}};
  btConvexHullShape hull;
  for (const Vec3& p : v) hull.addPoint(btVector3(p.x(), p.y(), p.z()));
  hull.setMargin(0.05);
  btCollisionObject object;
  object.setCollisionShape(&hull);
  btTransform pose = btTransform::getIdentity();
  pose.setOrigin(btVector3(0, 0, -1.0));
  object.setWorldTransform(pose);

  ProximityLayer layer({0.3, obstacles_only});
  layer.add_body(1, body.surface, body.positions);
  layer.add_chain(2, 0.15, chain);
  const int id = layer.add_collision_object(object);
  EXPECT_EQ(layer.kind(id), ComponentKind::obstacle);
  const auto faces = [&](const Vec3& shift) {
    std::vector<oracle::Triangle> f;
    for (const auto& [i, j, k] : {std::array{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}}) {
      f.push_back({v[i] + shift, v[j] + shift, v[k] + shift});
    }
    return f;
  };
  const auto expected = [&](const Vec3& shift) {
    return [&, shift](const Contact& c) {
      double d = INFINITY;
      for (const auto& f : faces(shift)) {
        if (c.a.kind == PrimitiveKind::triangle) {
          const auto& t = body.surface.triangles;
          const oracle::Triangle tri{body.positions.col(t(0, c.a.primitive)),
                                     body.positions.col(t(1, c.a.primitive)),
                                     body.positions.col(t(2, c.a.primitive))};
          d = std::min(d, oracle::triangle_triangle(tri, f).distance);
        } else {
          d = std::min(
              d, oracle::segment_triangle(chain.col(c.a.primitive), chain.col(c.a.primitive + 1), f)
                     .distance);
        }
      }
      return d - 0.05 - c.a.radius_um;
    };
  };
  EXPECT_GT(check(layer, id, expected(Vec3(0, 0, -1.0))), 3);
  // The caller moves its object: the layer reads the new pose.
  pose.setOrigin(btVector3(0, 0, -5.0));
  object.setWorldTransform(pose);
  EXPECT_EQ(check(layer, id, expected(Vec3(0, 0, -5.0))), 0);
  pose.setOrigin(btVector3(0, 0, -1.05));
  object.setWorldTransform(pose);
  EXPECT_GT(check(layer, id, expected(Vec3(0, 0, -1.05))), 3);
}

TEST_F(UserObject, StaticTriangleMesh) {
  // A tilted floor of two triangles, CCW seen from above.
  btTriangleMesh mesh;
  const oracle::Triangle t0{Vec3(-3, -3, -1.2), Vec3(3, -3, -1.0), Vec3(3, 3, -1.0)};
  const oracle::Triangle t1{Vec3(-3, -3, -1.2), Vec3(3, 3, -1.0), Vec3(-3, 3, -1.2)};
  for (const auto& t : {t0, t1}) {
    mesh.addTriangle(btVector3(t[0].x(), t[0].y(), t[0].z()),
                     btVector3(t[1].x(), t[1].y(), t[1].z()),
                     btVector3(t[2].x(), t[2].y(), t[2].z()));
  }
  btBvhTriangleMeshShape floor(&mesh, true);
  btCollisionObject object;
  object.setCollisionShape(&floor);
  ProximityLayer layer({0.3, obstacles_only});
  layer.add_body(1, body.surface, body.positions);
  layer.add_chain(2, 0.15, chain);
  const int id = layer.add_collision_object(object);
  const int n = check(layer, id, [&](const Contact& c) {
    const oracle::Triangle& f = c.b.primitive == 0 ? t0 : t1;
    if (c.a.kind == PrimitiveKind::triangle) {
      const auto& t = body.surface.triangles;
      return oracle::triangle_triangle(
                 {body.positions.col(t(0, c.a.primitive)), body.positions.col(t(1, c.a.primitive)),
                  body.positions.col(t(2, c.a.primitive))},
                 f)
          .distance;
    }
    return oracle::segment_triangle(chain.col(c.a.primitive), chain.col(c.a.primitive + 1), f)
               .distance -
           c.a.radius_um;
  });
  EXPECT_GT(n, 3);
}

}  // namespace
}  // namespace filosim
