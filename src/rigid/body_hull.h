#pragma once
// The collision shape of a rigid cell body: the convex hull of its boundary nodes
// (docs/architecture.md, "Rigid baseline", why a hull and not a convex decomposition), and how
// far the real surface lies inside that hull.
#include <memory>

#include "common/types.h"
#include "geometry/cell_geometry.h"

class btConvexHullShape;

namespace filosim::rigid {

struct BodyHull {
  std::unique_ptr<btConvexHullShape> shape;  ///< in the body frame given to make_body_hull
  int hull_vertices = 0;
  /// The largest distance of a boundary node below the hull's surface [µm]: where the body is
  /// concave, the rigid body collides that much too early there.
  double concavity_um = 0.0;
};

/// `to_body`: maps rest world coordinates to the rigid body's frame (centroid, principal axes).
/// `margin_um`: Bullet's collision margin, the hull is inflated by it.
BodyHull make_body_hull(const CellGeometry& cell, const Eigen::Isometry3d& to_body,
                        double margin_um);

}  // namespace filosim::rigid
