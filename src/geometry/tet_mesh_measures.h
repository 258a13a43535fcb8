#pragma once
// Volumes, centroids and the canonical node order of tetrahedral meshes.
#include "common/types.h"
#include "geometry/tet_mesh.h"

namespace filosim {

/// det[b − a, c − a, d − a] / 6: > 0 for a positively oriented tetrahedron [µm³].
double signed_tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
double signed_tet_volume(const TetMesh& mesh, Eigen::Index tet);

/// Σ of the tetrahedra's signed volumes [µm³].
double mesh_volume(const TetMesh& mesh);
/// The volume-weighted centroid [µm]; the mesh has positive volume.
Vec3 mesh_centroid(const TetMesh& mesh);

/// The same mesh with nodes sorted lexicographically by (x, y, z), each tetrahedron's indices
/// cyclically rotated (an even permutation, so the orientation is kept) to start at its
/// smallest one, and tetrahedra sorted by their indices; nodes that no tetrahedron uses are
/// dropped. Two meshes that differ only in numbering become identical.
TetMesh canonical_tet_mesh(const Mat3X& positions, const Mat4Xi& tets);

}  // namespace filosim
