#pragma once
// The implicit-Euler system matrix of a tet body over its free nodes (mechanics/component.h):
//   A = α M + β K,  α = 1 + h r_M,  β = h r_K + h²
// (M lumped, K = Σ R K_e Rᵀ), stored as the upper triangle that CHOLMOD reads. The pattern is
// built once; fill() rewrites the values each step, in parallel, entry by entry.
#include <vector>

#include "mechanics/sparse_cholesky.h"
#include "mechanics/tet_block_pattern.h"

namespace filosim {

class TetSystemMatrix {
 public:
  /// free_index[i]: the free-node index of node i (ascending with i), or −1 for a kinematic
  /// node, which is eliminated.
  TetSystemMatrix(const TetBlockPattern& pattern, const std::vector<Eigen::Index>& free_index);

  /// masses: per node [mg]; blocks: K (TetBlockPattern::assemble) [pN/µm].
  void fill(const std::vector<Mat3>& blocks, const VecX& masses, double alpha, double beta);

  /// 3f×3f upper triangle, f = number of free nodes, SPD when the body holds no rigid mode.
  const SparseUpper& matrix() const { return upper_; }

 private:
  SparseUpper upper_;
  std::vector<int> source_;     // per stored entry: 9 · block + (entry within the block)
  std::vector<int> mass_node_;  // per stored entry: the node whose mass is added, or −1
};

}  // namespace filosim
