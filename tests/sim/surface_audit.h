#pragma once
// An independent geometric audit of interpenetration (docs/architecture.md: a penetration is a
// negative surface-to-surface distance), computed from node positions alone with the exact
// closed forms of geometry/closest_points.h and a solid-angle inside test, never from the
// solver's own gaps.
#include "common/types.h"
#include "geometry/surface.h"

namespace filosim::test {

/// A closed triangulated surface at some positions (the boundary of a body).
struct PlacedSurface {
  const Mat3X& positions;  ///< 3×n node positions [µm]
  const Surface& surface;
};

/// Signed distance between two surfaces [µm]: the smallest triangle–triangle distance when
/// they are apart; when they intersect or a node of one lies inside the other, minus the
/// deepest such node's distance to the other surface (at most −0 for intersecting triangles).
double surface_gap_um(const PlacedSurface& a, const PlacedSurface& b);

/// Signed distance between a chain of capsules (node positions, radius) and a body's surface
/// [µm]: the smallest axis–triangle distance minus the radius; negative when a capsule dips
/// into the body (an axis node inside counts with its depth plus the radius).
double capsule_gap_um(const Mat3X& axis_nodes, double radius_um, const PlacedSurface& body);

/// Whether point p lies inside the closed surface (generalised winding number > ½).
bool inside(const Vec3& p, const PlacedSurface& s);

/// Distance from p to the surface [µm] (unsigned).
double distance_to_surface(const Vec3& p, const PlacedSurface& s);

}  // namespace filosim::test
