#pragma once
// Point location in a tetrahedral mesh and barycentric embedding (the roots of filopodia, the
// texture's particles): a point fixed in a tetrahedron follows the tetrahedron's nodes.
#include <optional>

#include "common/types.h"
#include "geometry/aabb_tree.h"
#include "geometry/filopodium_geometry.h"
#include "geometry/tet_mesh.h"

namespace filosim {

/// How far outside a tetrahedron, in barycentric units, a point still counts as in it: far above
/// the coordinates' rounding (~1e-16 times the element's condition), so that a point on a face
/// two tetrahedra share is in both whatever the rounding, and far below any distance that shows
/// in a mesh or a voxel (1e-10 of an edge).
inline constexpr double barycentric_tolerance = 1e-10;

/// Barycentric coordinates of p in tetrahedron `tet` of a mesh with node positions
/// `positions` (3×n): Σ b_i x_i = p, Σ b_i = 1. The tetrahedron is not degenerate.
Vec4 barycentric_coordinates(const Mat3X& positions, const Mat4Xi& tets, Eigen::Index tet,
                             const Vec3& p);

/// Σ b_i x_i of an embedding, at the node positions `positions` (rest or deformed).
Vec3 embedded_position(const Mat3X& positions, const Mat4Xi& tets, const TetEmbedding& e);

class TetLocator {
 public:
  /// Indexes the rest configuration of `mesh`; keeps a reference to it.
  explicit TetLocator(const TetMesh& mesh);

  /// The tetrahedron containing p and p's barycentric coordinates in it, or nothing if p is
  /// outside the mesh. A point on a shared face or within `tolerance` (in barycentric units)
  /// outside a tetrahedron is found too; of several candidates, the one in which p is deepest
  /// (largest smallest coordinate) wins, ties to the lower index.
  std::optional<TetEmbedding> locate(const Vec3& p, double tolerance = barycentric_tolerance) const;

 private:
  const TetMesh& mesh_;
  AabbTree tree_;
};

}  // namespace filosim
