#pragma once
// Shape quality of tetrahedra (run.json "mesh": min/max dihedral angle, radius–edge ratio).
#include <array>

#include "common/types.h"
#include "geometry/cell_geometry.h"
#include "geometry/tet_mesh.h"

namespace filosim {

/// The six interior dihedral angles of tetrahedron (a, b, c, d) [rad], at edges ab, ac, ad, bc,
/// bd, cd; the tetrahedron is not degenerate.
std::array<double, 6> dihedral_angles(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Circumradius / shortest edge: √6/4 ≈ 0.612 for the regular tetrahedron, unbounded for
/// slivers and needles. Infinite for a degenerate (flat) tetrahedron.
double radius_edge_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Extremes over all tetrahedra (degrees for angles).
MeshQuality mesh_quality(const TetMesh& mesh);

/// Mean edge length over all tetrahedra's edges (each edge counted once per tetrahedron) [µm].
double mean_edge_length(const TetMesh& mesh);

}  // namespace filosim
