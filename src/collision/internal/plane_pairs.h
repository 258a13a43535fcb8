#pragma once
// Our primitives against a plane obstacle, analytically (GJK takes no planes: a plane is not a
// bounded convex shape). The solid is the half-space behind the plane.
#include "collision/internal/pair_geometry.h"

namespace filosim {

struct Plane {
  Vec3 point_um = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  ///< unit, pointing out of the solid
  /// Signed height of x above the plane [µm].
  double height(const Vec3& x) const { return normal.dot(x - point_um); }
};

/// a = the triangle, b = the plane: a's point is its lowest point (the mean of the lowest
/// vertices where several are equally low), b's its projection on the plane.
PairGeometry triangle_plane(const TriangleVertices& triangle, const Plane& plane);

/// a = the capsule (its lowest axis point), b = the plane.
PairGeometry capsule_plane(const Capsule& capsule, const Plane& plane);

}  // namespace filosim
