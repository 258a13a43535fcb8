#pragma once
// Point location in a rest tetrahedral mesh: which tetrahedron holds a point, if any. The
// texture uses it to keep a filopodium's particles out of its own body near the root.
// (A uniform grid of tetrahedron bounding boxes; geometry/ may bring its own locator for root
// embeddings, in which case the two are to be unified.)
#include <cstdint>
#include <vector>

#include "common/types.h"
#include "geometry/filopodium_geometry.h"
#include "geometry/tet_mesh.h"

namespace filosim {

class TetLocator {
 public:
  /// Indexes every tetrahedron of the mesh's rest positions.
  explicit TetLocator(const TetMesh& mesh);

  /// The tetrahedron containing p (barycentric weights all >= −1e-12), or tet = −1 if p lies
  /// outside the mesh. Where several qualify (p on a shared face), the lowest index.
  TetEmbedding locate(const Vec3& p) const;
  bool contains(const Vec3& p) const { return locate(p).tet >= 0; }

 private:
  std::int64_t cell_of(const Vec3& p) const;

  const TetMesh* mesh_;
  std::vector<Mat3> inverse_edges_;  ///< per tet: [x1−x0, x2−x0, x3−x0]⁻¹
  Vec3 origin_ = Vec3::Zero();
  double cell_size_ = 1.0;
  Vec3i dims_ = Vec3i::Zero();
  std::vector<std::int32_t> cell_start_;  ///< CSR over grid cells: tets of cell c are
  std::vector<std::int32_t> cell_tets_;   ///< cell_tets_[cell_start_[c] … cell_start_[c+1])
};

}  // namespace filosim
