#pragma once
// Outward normals of a body's boundary surface.
#include "common/types.h"
#include "geometry/surface.h"

namespace filosim {

/// Unit outward normal of surface triangle t at `positions` (3×n mesh nodes).
Vec3 triangle_normal(const Mat3X& positions, const Surface& surface, Eigen::Index t);

/// Per mesh node (3×n): the area-weighted mean of the adjacent boundary triangles' normals,
/// normalised; zero for interior nodes. Interpolated over a triangle, it gives a normal field
/// that varies continuously across edges, unlike the triangles' own normals.
Mat3X vertex_normals(const Mat3X& positions, const Surface& surface);

/// The normal field of vertex_normals at barycentric point `barycentric` of triangle t,
/// normalised.
Vec3 interpolated_normal(const Mat3X& vertex_normals, const Surface& surface, Eigen::Index t,
                         const Vec3& barycentric);

}  // namespace filosim
