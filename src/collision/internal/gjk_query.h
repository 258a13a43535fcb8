#pragma once
// Bullet's GJK closest points between two convex shapes, set up for µm (docs/architecture.md,
// "Collision"), with EPA for intersecting cores, counted.
//
// Bullet's absolute defaults on this path, each checked for µm:
// - btVoronoiSimplexSolver's equal-vertex threshold (1e-12, a squared length, in double
//   builds): a new support point within 1e-6 µm of the simplex ends GJK, so features shorter
//   than that (a nearly collapsed segment) are resolved only to ~1e-6 µm. It is set to
//   kEqualVertexThresholdUm2 (1e-10 µm).
// - Margins: shapes are inflated by their margin (CONVEX_DISTANCE_MARGIN = 0.04 by default,
//   four contact distances in µm). Triangles and boxes we build get margin 0; a capsule's margin
//   is its radius and a sphere's its radius, so GJK's distance is surface to surface.
// - ClosestPointInput::m_maximumDistanceSquared (BT_LARGE_FLOAT): set per query to the alarm
//   distance plus both margins, so GJK stops early only for pairs beyond the alarm distance.
// - gGjkEpaPenetrationTolerance (1e-12 in double builds, a process-wide global shared with the
//   rigid engine): cores closer than 1e-12 µm with a degenerate simplex go to EPA. Right for µm
//   as it is; tests check the value rather than this layer changing a shared global.
// - Compiled-in constants: REL_ERROR2 = 1e-12 (GJK stops on a squared core distance below
//   1e-12 µm², so cores within 1e-6 µm are resolved to about that), and btGjkEpa2's GJK/EPA
//   accuracies of 1e-12 (double builds). Neither can be set; both are fine at µm scale.
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <btBulletCollisionCommon.h>

#include "collision/internal/bullet_types.h"

namespace filosim {

/// Support points closer than sqrt of this [µm²] count as one (see above).
inline constexpr double kEqualVertexThresholdUm2 = 1e-20;

class GjkQuery {
 public:
  struct Result {
    bool found = false;               ///< false: the pair is beyond the distance asked for
    Vec3 normal_on_b = Vec3::Zero();  ///< unit, from B to A (moving A along it separates)
    Vec3 point_on_a = Vec3::Zero();   ///< on A's surface (margin included)
    Vec3 point_on_b = Vec3::Zero();   ///< on B's surface (margin included)
    double distance = 0.0;            ///< surface to surface, negative when penetrating
    bool used_epa = false;
  };

  GjkQuery();
  GjkQuery(const GjkQuery&) = delete;
  GjkQuery& operator=(const GjkQuery&) = delete;

  /// Closest points of two convex shapes if their surfaces are closer than max_distance_um.
  Result closest(const btConvexShape& a, const btTransform& ta, const btConvexShape& b,
                 const btTransform& tb, double max_distance_um);

  long gjk_calls() const { return gjk_calls_; }
  long epa_calls() const { return epa_.calls; }

 private:
  // The EPA solver, counting its calls so the report can say how rare penetration was.
  struct CountingEpa : btGjkEpaPenetrationDepthSolver {
    long calls = 0;
    bool calcPenDepth(btSimplexSolverInterface& simplex, const btConvexShape* a,
                      const btConvexShape* b, const btTransform& ta, const btTransform& tb,
                      btVector3& v, btVector3& wa, btVector3& wb, btIDebugDraw* draw) override {
      ++calls;
      return btGjkEpaPenetrationDepthSolver::calcPenDepth(simplex, a, b, ta, tb, v, wa, wb, draw);
    }
  };

  btVoronoiSimplexSolver simplex_;
  CountingEpa epa_;
  long gjk_calls_ = 0;
};

}  // namespace filosim
