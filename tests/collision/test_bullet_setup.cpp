// The Bullet settings the narrowphase relies on (gjk_query.h): double precision, the EPA
// tolerance global left at its µm-safe value, margins of the shapes we build, and the
// importer skipping a .bullet file's dynamic bodies.
#include <gtest/gtest.h>

#include <BulletCollision/CollisionShapes/btTriangleShape.h>

#include "collision/internal/gjk_query.h"
#include "collision/internal/obstacle_set.h"
#include "collision/internal/scene_obstacles.h"

extern btScalar gGjkEpaPenetrationTolerance;  // defined in BulletCollision, declared nowhere

namespace filosim {
namespace {

TEST(BulletSetup, DoublePrecisionAndTolerancesForMicrometres) {
  EXPECT_EQ(sizeof(btScalar), 8u);
  EXPECT_EQ(gGjkEpaPenetrationTolerance, 1e-12);
  EXPECT_LE(kEqualVertexThresholdUm2, 1e-18);
}

TEST(BulletSetup, BoxesWeBuildHaveNoMargin) {
  ObstacleSet set;
  ObstacleSpec box;
  box.shape = ObstacleShape::box;
  box.half_extents_um = Vec3(1, 2, 3);
  add_scene_obstacle(set, box);
  ASSERT_EQ(set.pieces().size(), 1u);
  EXPECT_EQ(set.pieces()[0].convex->getMargin(), 0.0);
  // Exact extents: the support point along (1, 1, 1) is the corner.
  const btVector3 corner = set.pieces()[0].convex->localGetSupportingVertex(btVector3(1, 1, 1));
  EXPECT_EQ(from_bt(corner), Vec3(1, 2, 3));
}

TEST(BulletSetup, GjkDistancesAreExactFromTheAlarmDistanceDownToContact) {
  // A ball (a point core with its radius as margin) above a triangle's face, at surface
  // distances from 0.2 µm down to 1e-9 µm: GJK's absolute tolerances do not show at µm scale.
  GjkQuery gjk;
  btTriangleShape tri(btVector3(0, 0, 0), btVector3(1, 0, 0), btVector3(0, 1, 0));
  tri.setMargin(0.0);
  btSphereShape ball(0.1);
  btTransform pose = btTransform::getIdentity();
  for (const double gap : {0.2, 0.01, 2e-6, 1e-9}) {
    pose.setOrigin(btVector3(0.2, 0.3, 0.1 + gap));
    const auto r = gjk.closest(ball, pose, tri, btTransform::getIdentity(), 0.3);
    ASSERT_TRUE(r.found);
    EXPECT_NEAR(r.distance, gap, 1e-15) << gap;
    EXPECT_LT((r.normal_on_b - Vec3::UnitZ()).norm(), 1e-12);
    EXPECT_LT((r.point_on_b - Vec3(0.2, 0.3, 0)).norm(), 1e-12);
  }
  EXPECT_EQ(gjk.epa_calls(), 0);
}

}  // namespace
}  // namespace filosim
