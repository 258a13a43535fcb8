#pragma once
// The narrowphase pairs done by our own exact closest points (geometry/closest_points.h):
// triangle–triangle (body–body, body–mesh obstacle) and capsule–capsule (chain–chain), because
// Bullet 3.24 keeps its analytic capsule routine file-static and GJK takes no triangle pairs
// any better than the closed forms.
#include <optional>
#include <span>

#include "collision/internal/pair_geometry.h"

namespace filosim {

/// Two body triangles by contact.h's rule for two surfaces: along the bisector of their outward
/// normals, between their facing points. None when they are at least `alarm_um` apart (closest
/// distance) or do not face each other along the bisector. Weights are barycentric.
std::optional<PairGeometry> triangle_pair(const TriangleVertices& a, const TriangleVertices& b,
                                          double alarm_um);

/// A body triangle (3 points) or a capsule's axis (2 points, `radius_um` > 0) against one face
/// of a mesh obstacle, a closed surface wound outwards (contact.h, "Mesh obstacles"). Where the
/// core's projection along the face's outward normal N meets the face, n = −N and the gap is
/// the core's lowest height above the face's plane there, minus the radius. Where the face's
/// closest point is on its rim, at a convex fold or a border of the surface, with the core's
/// closest point outside the mesh there (in front of the face, beyond the neighbour across the
/// rim), the closest-point distance along its direction if that is smaller. Empty when neither
/// applies or the surfaces are at least `alarm_um` apart. Weights are over the core's points.
std::optional<PairGeometry> core_mesh_face(std::span<const Vec3> core, double radius_um,
                                           const MeshFace& face, double alarm_um);

/// Closest points of the axes; crossing axes get their common perpendicular (contact.h).
/// Weights are (1 − t, t) over the axis ends.
PairGeometry capsule_pair(const Capsule& a, const Capsule& b);

}  // namespace filosim
