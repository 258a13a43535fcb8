#pragma once
// The compliance of the constraint rows, W = h Σ_c H_c A_c⁻¹ H_cᵀ (paper eq. 4;
// docs/architecture.md, "Response"), and the correction that an impulse λ causes.
//
// For every component c that some row touches: H_c (m_c × n_c, sparse, the rows touching c in
// ascending order) and its block W_c = h H_c A_c⁻¹ H_cᵀ from c's own operator
// (Component::compliance: for a body, one forward substitution L⁻¹ H_cᵀ with this step's factor
// in the exact mode, or the cached rest compliance rotated per node in the warped mode,
// tet_body.h; the block Thomas sweep for a beam chain). W is the sum of the W_c scattered to the
// global rows, so two rows couple only when they share a component. Components are processed in
// parallel (oneTBB); W is summed serially in component order, so its bits do not depend on the
// thread count.
//
// The correction of component c, Δv_c = A_c⁻¹ H_cᵀ λ_c (Component::velocity_change: one more
// solve per component with the same operator, ~4 nnz(L) flops for a body, O(36 n) for a beam
// chain), is computed before it is applied (Component::apply_velocity_change, the only way the
// Component interface moves a component; rotations advance through its exponential map), so
// that rows left out of W can be evaluated at it first (sim/deferred_rows.h).
#include <span>
#include <vector>

#include <Eigen/SparseCore>

#include "common/types.h"
#include "mechanics/component.h"
#include "mechanics/constraint_row.h"

namespace filosim {

using SparseMatrix = Eigen::SparseMatrix<double>;  ///< column major

class Compliance {
 public:
  /// Builds H_c and W for `rows` at this step's factorisations (each component's
  /// free_motion() has run). `components[i]` is the component that entries with component = i
  /// refer to; components no row touches are not solved. h: time step [s], > 0.
  /// Throws std::invalid_argument if the rows are malformed (structural_problems()).
  Compliance(std::span<const ConstraintRow> rows, std::span<Component* const> components, double h);

  Eigen::Index row_count() const { return row_count_; }
  /// W, row_count × row_count, symmetric positive semidefinite, both triangles stored
  /// [row unit per (pN·s)]: δ = δ_free + W λ.
  const SparseMatrix& matrix() const { return w_; }
  /// Moves W out (make_lcp_problem); matrix() is empty afterwards. The rest (rows_of(),
  /// jacobian(), apply_correction()) does not use W.
  SparseMatrix take_matrix() {
    SparseMatrix out;
    out.swap(w_);  // Eigen 3.4's SparseMatrix has no move constructor: std::move would copy
    return out;
  }

  /// The components that at least one row touches, ascending.
  const std::vector<int>& touched_components() const { return touched_; }
  /// The global indices of the rows touching component c, ascending (empty if none).
  std::span<const Eigen::Index> rows_of(int component) const;
  /// H_c: rows_of(c).size() × dof_count of c.
  const SparseRowMatrix& jacobian(int component) const;

  /// g_c = H_cᵀ λ_c, the generalised impulse on component c; λ has row_count entries [pN·s].
  VecX generalized_impulse(int component, const Eigen::Ref<const VecX>& impulse) const;
  /// Δv_c = A_c⁻¹ H_cᵀ λ_c of every touched component, in parallel (each component alone),
  /// indexed like `components`, the list given to the constructor; empty for the untouched
  /// ones. Nothing moves. Throws NumericalError if λ is not finite.
  std::vector<VecX> velocity_changes(const Eigen::Ref<const VecX>& impulse,
                                     std::span<Component* const> components) const;
  /// Applies velocity_changes()'s result to every touched component, in parallel.
  void apply_velocity_changes(const std::vector<VecX>& velocity_changes,
                              std::span<Component* const> components) const;
  /// apply_velocity_changes(velocity_changes(λ)).
  void apply_correction(const Eigen::Ref<const VecX>& impulse,
                        std::span<Component* const> components) const;

 private:
  struct PerComponent {
    std::vector<Eigen::Index> rows;  ///< global row indices, ascending
    SparseRowMatrix jacobian;        ///< H_c
  };
  const PerComponent& of(int component) const;
  /// W from the per-component blocks W_c (indexed like touched_), summed in component order.
  SparseMatrix scatter_blocks(const std::vector<MatX>& blocks) const;
  VecX local_impulse(const PerComponent& pc, const Eigen::Ref<const VecX>& impulse) const;

  Eigen::Index row_count_ = 0;
  std::vector<PerComponent> per_component_;  ///< indexed by component; empty when untouched
  std::vector<int> touched_;
  SparseMatrix w_;
};

}  // namespace filosim
