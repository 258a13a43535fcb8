#pragma once
// The compliance of a tet body's free nodes under its rest system matrix
// A₀ = α M + β K₀ (K₀ the stiffness at the rest shape), which the "warped" compliance mode
// rotates node by node (tet_body.h; docs/architecture.md, "Response"; Saupin, Duriez & Cotin
// 2008).
//
// A₀ is factorised once. The 3×3 blocks C_ij = E_iᵀ A₀⁻¹ E_j (E_i: the three columns of free
// node i) between the nodes that constraint rows have touched are computed when a node is
// first touched (one solve with A₀ per new node and axis, batched) and kept for the rest of the
// run, because A₀ never changes. The compliance of rows H (written in the rest frame) is then
// H C Hᵀ over the cached nodes: no substitution with a factor per row and step, which is what
// the exact mode pays (m right-hand sides through L per body and step).
//
// Memory: 9 p² doubles for p cached nodes (p = 1000: 72 MB).
#include <vector>

#include "common/types.h"
#include "mechanics/component.h"
#include "mechanics/sparse_cholesky.h"

namespace filosim {

/// Rows of H written node by node: row r is the sum over its groups g in [begin[r], begin[r+1])
/// of entry[g]ᵀ times the three DoFs of free node node[g]. What the compliance needs of a row
/// is its nodes, so the rows are kept that way rather than as scalar entries.
struct NodeGroupedRows {
  std::vector<int> begin{0};
  std::vector<Eigen::Index> node;
  std::vector<Vec3> entry;

  Eigen::Index rows() const { return static_cast<Eigen::Index>(begin.size()) - 1; }
  void clear();
  /// Appends one row from a row of H given by DoF (columns ascending, as in a row-major
  /// SparseMatrix): a node's entries are consecutive, each node becomes one group.
  void add_row(const SparseRowMatrix& h, Eigen::Index r);
};

class RestCompliance {
 public:
  /// Analyses and factorises A₀ (upper triangle over the free DoFs, 3 per free node, SPD) and
  /// clears the cache. Throws NumericalError if A₀ is not positive definite or not finite.
  void factorize(const SparseUpper& rest_system);
  bool ready() const { return factor_.status() == CholeskyStatus::ok; }
  /// DoFs of A₀ (3 × free nodes).
  Eigen::Index size() const { return factor_.size(); }

  /// out = A₀⁻¹ rhs (size() × k). Same concurrency rule as SparseCholesky::solve.
  void solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const;

  /// out ≈ A₀⁻¹ rhs through a float copy of the factor (SparseCholesky::
  /// single_precision_solve): a preconditioner's application, not the compliance.
  void approximate_solve(const Eigen::Ref<const VecX>& rhs, Eigen::Ref<VecX> out) const;

  /// H A₀⁻¹ Hᵀ (k × k, symmetric) for rows H (k × size()) from the cached node blocks; the
  /// nodes H touches that are not cached yet are added first, in the order they appear in H.
  MatX quadratic_form(const NodeGroupedRows& rows);
  MatX quadratic_form(const SparseRowMatrix& rows);

  /// How many free nodes have their blocks cached.
  Eigen::Index cached_nodes() const { return static_cast<Eigen::Index>(node_.size()); }

  // ---- Run state: checkpoint and resume (common/state_archive.h) --------------------------
  /// Visits the cache's recipe: which nodes, in which order, in which calls of add_nodes. The
  /// blocks themselves (9 p² doubles, tens of MB rewritten after every frame) are not saved: a
  /// restore makes them again by the same calls (the same solves with A₀, batch by batch, so
  /// the same bits), which is also what decides which of a pair's columns gave its block.
  /// factorize() must have run before a restore.
  template <class Archive>
  void persist_run_state(Archive& archive) {
    std::vector<Eigen::Index> nodes = node_;
    archive(nodes)(additions_);
    if constexpr (Archive::reads) rebuild(nodes);
  }
  // ---- end of run state --------------------------------------------------------------------

 private:
  void add_nodes(const std::vector<Eigen::Index>& free_nodes);
  void rebuild(const std::vector<Eigen::Index>& nodes);  // the cache of `nodes`, by additions_

  SparseCholesky factor_;
  std::vector<int> slot_;                ///< per free node: its slot in blocks_, −1 if not cached
  std::vector<Eigen::Index> node_;       ///< per slot: the free node
  MatX blocks_;                          ///< C by slots, 3 capacity square; the used part 3p × 3p
  std::vector<Eigen::Index> additions_;  ///< how many nodes each call of add_nodes added
  // Workspaces of quadratic_form, kept so that a step allocates nothing once they have grown.
  std::vector<Eigen::Index> fresh_;
  std::vector<Eigen::Index> bundle_begin_;  ///< the first row of each run of rows on the same nodes
  MatX t_;
};

}  // namespace filosim
