#pragma once
// The fixed 3×3-block sparsity of a tetrahedral mesh's stiffness matrix (one block per pair of
// nodes sharing a tetrahedron, both (i, j) and (j, i) stored) and its deterministic parallel
// assembly: every block sums its element contributions in increasing tetrahedron order, so the
// bits do not depend on the thread count (docs/architecture.md, "Speed by design").
#include <Eigen/SparseCore>
#include <vector>

#include "common/types.h"
#include "mechanics/tet_element.h"

namespace filosim {

class TetBlockPattern {
 public:
  /// tets: 4×m node indices, each < node_count.
  TetBlockPattern(const Mat4Xi& tets, Eigen::Index node_count);

  Eigen::Index node_count() const { return static_cast<Eigen::Index>(row_begin_.size()) - 1; }
  Eigen::Index block_count() const { return static_cast<Eigen::Index>(column_.size()); }
  /// Blocks of node row i are [row_begin(i), row_begin(i + 1)), columns ascending.
  int row_begin(Eigen::Index i) const { return row_begin_[static_cast<size_t>(i)]; }
  int column(int block) const { return column_[static_cast<size_t>(block)]; }
  int diagonal(Eigen::Index i) const { return diagonal_[static_cast<size_t>(i)]; }

  /// The blocks of R K_e Rᵀ summed over the mesh [pN/µm]: rotated_gradients[e] = R_e ∇N of
  /// tetrahedron e (tet_element.h), rest[e] its rest data. blocks is resized to block_count().
  void assemble(const std::vector<TetRestData>& rest, const std::vector<Mat34>& rotated_gradients,
                const LameParameters& lame, std::vector<Mat3>& blocks) const;

  /// K as a 3n×3n sparse matrix (both triangles), for tests and reports.
  Eigen::SparseMatrix<double> to_sparse(const std::vector<Mat3>& blocks) const;

 private:
  std::vector<int> row_begin_;
  std::vector<int> column_;
  std::vector<int> diagonal_;
  // Contributions of block k: contributions_[contribution_begin_[k] ...], each 16 tet + 4 a + b,
  // ascending.
  std::vector<int> contribution_begin_;
  std::vector<int> contributions_;
  // Per block (i, j): the index of block (j, i). A lower block is its mirror's transpose bit
  // for bit (the same tetrahedra in the same order, each contribution the transpose of the
  // other's: tet_stiffness_block), so only the upper ones are summed.
  std::vector<int> mirror_;
};

}  // namespace filosim
