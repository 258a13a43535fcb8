// Signed gaps between capsule chains and the analytic obstacles, against closed forms and a
// dense sampling of the segments (the golden-section search must find the true minimum).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/obstacle_distance.h"
#include "small_meshes.h"

namespace filosim {
namespace {

using test::chain;

TEST(ObstacleDistance, ClosedFormsForEachSolid) {
  const auto plane = AnalyticObstacle::half_space(Vec3(0, 0, 1), Vec3(0, 0, 2));  // z > 1 free
  // Lowest node at z = 0.4: 0.6 below the plane, minus the radius.
  EXPECT_NEAR(chain_obstacle_gap(chain({{0, 0, 3}, {1, 0, 0.4}, {2, 0, 2}}), 0.1, plane), -0.7,
              1e-12);
  const auto box = AnalyticObstacle::box(Vec3::Zero(), Vec3(1, 2, 3));
  // A segment passing 0.5 above the box's top face, crossing it from side to side.
  EXPECT_NEAR(chain_obstacle_gap(chain({{-3, 0, 3.5}, {3, 0, 3.5}}), 0.2, box), 0.3, 1e-9);
  // Past the edge x = 1, z = 3: the points (1.5 + t, 0, 4 − t) are (0.5 + t, 1 − t) from it,
  // nearest at t = 0.25, 0.75·√2 away.
  EXPECT_NEAR(chain_obstacle_gap(chain({{1.5, 0, 4}, {2.5, 0, 3}}), 0.0, box),
              0.75 * std::sqrt(2.0), 1e-9);
  // Through the box's centre: as deep as the nearest face (x = ±1).
  EXPECT_NEAR(chain_obstacle_gap(chain({{0, -5, 0}, {0, 5, 0}}), 0.1, box), -1.1, 1e-9);
  const auto ball = AnalyticObstacle::ball(Vec3(0, 0, 0), 2.0);
  // A chord at distance 1.5 from the centre.
  EXPECT_NEAR(chain_obstacle_gap(chain({{-4, 1.5, 0}, {4, 1.5, 0}}), 0.25, ball), -0.75, 1e-9);
}

TEST(ObstacleDistance, FindsTheMinimumAlongRandomSegments) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  const std::vector<AnalyticObstacle> solids{
      AnalyticObstacle::box(Vec3(0.5, -0.5, 0), Vec3(1, 2, 0.5)),
      AnalyticObstacle::ball(Vec3(-1, 0, 1), 1.5),
      AnalyticObstacle::half_space(Vec3(0, 0, -1), Vec3(1, 1, 1))};
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    for (const AnalyticObstacle& s : solids) {
      double sampled = 1e9;
      for (int k = 0; k <= 20000; ++k) {
        sampled = std::min(sampled, s.signed_distance(a + (b - a) * (k / 20000.0)));
      }
      const double found = chain_obstacle_gap(chain({a, b}), 0.0, s);
      EXPECT_LE(found, sampled + 1e-12);
      // Samples lie within half a step of the true minimiser, and the distance changes by
      // at most 1 per unit length.
      EXPECT_GE(found, sampled - 0.5 * (b - a).norm() / 20000.0 - 1e-12);
    }
  }
}

TEST(ObstacleDistance, WallsFaceIntoTheDomain) {
  const auto walls = domain_walls(Vec3(0, 0, 0), Vec3(10, 8, 6));
  ASSERT_EQ(walls.size(), 6u);
  const Vec3 inside(2, 3, 1);  // 1 from the floor, 2 from x = 0, ...
  double nearest = 1e9;
  for (const auto& w : walls) nearest = std::min(nearest, w.signed_distance(inside));
  EXPECT_DOUBLE_EQ(nearest, 1.0);
  double beyond = 1e9;
  for (const auto& w : walls) beyond = std::min(beyond, w.signed_distance(Vec3(11, 3, 1)));
  EXPECT_DOUBLE_EQ(beyond, -1.0);
}

}  // namespace
}  // namespace filosim
