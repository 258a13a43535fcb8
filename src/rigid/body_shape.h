#pragma once
// The collision shape of a rigid cell body (docs/architecture.md, "Rigid baseline"): the
// convex hull of its boundary nodes where that hull lies close to the surface, otherwise a
// compound of convex pieces from Bullet's extras' approximate convex decomposition (HACD,
// Mamou & Ghorbel 2009) of its boundary triangles, each piece the hull of one surface patch.
//
// How close is close: `tolerance_um`. The convex hull of a body with dents lies above them by
// up to the dents' depth (the hull's *concavity*), so two rigid hulls would stop that far
// before their surfaces meet. Above the tolerance the body is decomposed, with HACD's
// concavity bound set to the tolerance, and the pieces' own concavity (how far the patch
// surfaces lie below their pieces' hulls) is measured and reported.
#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>

#include <memory>
#include <string>
#include <vector>

#include "common/types.h"
#include "geometry/cell_geometry.h"

namespace filosim::rigid {

struct BodyShape {
  std::unique_ptr<btCollisionShape> shape;  ///< in the body frame given to make_body_shape
  std::vector<std::unique_ptr<btConvexHullShape>> pieces;  ///< a compound's children
  std::string kind;                                        ///< "convex hull" or "compound"
  int hull_vertices = 0;                                   ///< over all pieces
  /// The convex hull's concavity [µm]: the largest distance of a boundary node below it.
  double hull_concavity_um = 0.0;
  /// The shape's own: the hull's for a hull, the largest over the pieces for a compound.
  double concavity_um = 0.0;
};

/// `to_body`: maps rest world coordinates to the rigid body's frame. `margin_um`: Bullet's
/// collision margin of every convex shape, which inflates it.
BodyShape make_body_shape(const CellGeometry& cell, const Eigen::Isometry3d& to_body,
                          double margin_um, double tolerance_um);

}  // namespace filosim::rigid
