#pragma once
// Signed distances to the analytic obstacles (plane, box, sphere, and each wall of the domain as
// a plane), for placing generated filopodia clear of them at the start. Mesh and .bullet
// obstacles need Bullet's shapes: the whole start, every obstacle kind included, is checked
// afterwards by the collision layer (collision/start_clearance.h).
#include <optional>
#include <vector>

#include "common/types.h"
#include "scene/scene.h"

namespace filosim {

/// A convex solid given by its signed distance (negative inside).
class AnalyticObstacle {
 public:
  enum class Kind { half_space, box, ball };
  static AnalyticObstacle half_space(const Vec3& point, const Vec3& outward_normal);
  static AnalyticObstacle box(const Vec3& center, const Vec3& half_extents);
  static AnalyticObstacle ball(const Vec3& center, double radius);

  double signed_distance(const Vec3& p) const;

 private:
  Kind kind_ = Kind::half_space;
  Vec3 a_ = Vec3::Zero();  // half-space: a point; box, ball: the centre
  Vec3 b_ = Vec3::Zero();  // half-space: the unit normal; box: the half extents
  double radius_ = 0.0;
};

/// The smallest gap between the capsules of chain `nodes` (3×(k+1), radius r) and the solid.
/// Exact for these solids: a convex solid's signed distance is convex along a segment, so its
/// minimum is found by golden-section search.
double chain_obstacle_gap(const Mat3X& nodes, double radius, const AnalyticObstacle& obstacle);

/// The analytic solids of the scene's obstacle `spec` (one for plane, box, sphere; none for
/// mesh and .bullet files).
std::optional<AnalyticObstacle> analytic_obstacle(const ObstacleSpec& spec);
/// The domain's six faces as half-spaces whose solid lies outside the domain (`walls = true`).
std::vector<AnalyticObstacle> domain_walls(const Vec3& domain_min, const Vec3& domain_max);

}  // namespace filosim
