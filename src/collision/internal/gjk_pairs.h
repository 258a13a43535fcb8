#pragma once
// The narrowphase pairs done by Bullet's GJK (and EPA for intersecting cores): capsule–triangle
// and our primitives against convex obstacles (docs/architecture.md, "Collision").
#include <optional>

#include "collision/internal/gjk_query.h"
#include "collision/internal/pair_geometry.h"

namespace filosim {

/// a = the capsule, b = the triangle (a body's or a mesh obstacle's, outward by its winding).
/// Empty when the surfaces are at least alarm_um apart.
std::optional<PairGeometry> capsule_triangle(GjkQuery& gjk, const Capsule& capsule,
                                             const TriangleVertices& triangle, double alarm_um);

/// a = the triangle, b = the convex obstacle (its surface point; no weights).
std::optional<PairGeometry> triangle_convex(GjkQuery& gjk, const TriangleVertices& triangle,
                                            const btConvexShape& shape, const btTransform& pose,
                                            double alarm_um);

/// a = the capsule, b = the convex obstacle.
std::optional<PairGeometry> capsule_convex(GjkQuery& gjk, const Capsule& capsule,
                                           const btConvexShape& shape, const btTransform& pose,
                                           double alarm_um);

}  // namespace filosim
