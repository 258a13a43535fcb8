#pragma once
// The narrowphase pairs done by our own exact closest points (geometry/closest_points.h):
// triangle–triangle (body–body, body–mesh obstacle) and capsule–capsule (chain–chain), because
// Bullet 3.24 keeps its analytic capsule routine file-static and GJK takes no triangle pairs
// any better than the closed forms.
#include "collision/internal/pair_geometry.h"

namespace filosim {

/// Closest points, or for intersecting triangles the directional penetration along the
/// outward normals (contact.h). Weights are barycentric.
PairGeometry triangle_pair(const TriangleVertices& a, const TriangleVertices& b);

/// Closest points of the axes; crossing axes get their common perpendicular (contact.h).
/// Weights are (1 − t, t) over the axis ends.
PairGeometry capsule_pair(const Capsule& a, const Capsule& b);

}  // namespace filosim
