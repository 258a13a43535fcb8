#pragma once
// Exact distances between the primitives of exported meshes (points, segments, triangles) and
// point-in-tetrahedron, for the interpenetration audit. Written independently of
// geometry/closest_points.h, which the collision detection under audit uses: a segment pair is
// solved through its common perpendicular or an endpoint, a point–triangle pair through the
// plane projection or an edge, and a crossing through signs of volumes.
#include "common/types.h"

namespace filosim::test {

/// Distance from p to the segment [a, b] (a point where a == b).
double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b);

/// Distance from p to the (closed) triangle t0 t1 t2; degenerate triangles are their edges.
double point_triangle_distance(const Vec3& p, const Vec3& t0, const Vec3& t1, const Vec3& t2);

/// Distance between the segments [a0, a1] and [b0, b1].
double segment_segment_distance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1);

/// Whether the segment passes through the triangle's interior or boundary, not lying in its
/// plane (coplanar contact shows up as a zero edge distance instead).
bool segment_crosses_triangle(const Vec3& a0, const Vec3& a1, const Vec3& t0, const Vec3& t1,
                              const Vec3& t2);

/// Distance between the segment and the triangle; 0 where they meet.
double segment_triangle_distance(const Vec3& a0, const Vec3& a1, const Vec3& t0, const Vec3& t1,
                                 const Vec3& t2);

/// Distance between two triangles; 0 where they meet (the closest pair always involves an edge
/// of one of them, and meeting triangles have an edge of one through the other).
double triangle_triangle_distance(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0,
                                  const Vec3& b1, const Vec3& b2);

/// Whether p lies in the tetrahedron (boundary included, within a relative 1e-12 of its
/// volume), whatever the sign of its orientation.
bool point_in_tetrahedron(const Vec3& p, const Vec3& x0, const Vec3& x1, const Vec3& x2,
                          const Vec3& x3);

}  // namespace filosim::test
