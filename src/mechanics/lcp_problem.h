#pragma once
// The mixed linear complementarity problem of one step (paper eq. 4; docs/architecture.md,
// "Response"):
//
//     δ = q + W λ,   equality rows: δ = 0 (λ free),   contact rows: δ ≥ 0 ⊥ λ ≥ 0,
//
// with W symmetric positive semidefinite and q = δ_free. It is the optimality condition of the
// convex quadratic program min ½ λᵀWλ + qᵀλ subject to λ ≥ 0 on the contact rows, so δ = q + Wλ
// is the same for every solution even where λ is not unique (redundant rows), and a solution
// exists unless some direction d (d ≥ 0 on contacts) has W d = 0 and qᵀd < 0 (an infeasible
// step).
#include <span>
#include <vector>

#include <Eigen/SparseCore>

#include "common/types.h"
#include "mechanics/constraint_row.h"

namespace filosim {

struct LcpProblem {
  /// W: m × m, symmetric positive semidefinite, both triangles stored [row unit per impulse].
  Eigen::SparseMatrix<double> compliance;
  VecX free_violation;                ///< q = δ_free, m entries [row unit]
  std::vector<ConstraintKind> kinds;  ///< m entries
  std::vector<int> blocks;            ///< m entries: equality block id, or -1
  VecX residual_scale;                ///< m entries [µm per row unit], > 0

  Eigen::Index size() const { return free_violation.size(); }
};

/// The problem of `rows` with their compliance W (Compliance::matrix(), or moved out of it by
/// Compliance::take_matrix(), which spares a copy of W per step: a few MB in crowded contact).
LcpProblem make_lcp_problem(std::span<const ConstraintRow> rows,
                            Eigen::SparseMatrix<double> compliance);

/// δ = q + W λ [row unit].
VecX violations(const LcpProblem& problem, const Eigen::Ref<const VecX>& impulse);
/// W v over the columns of v's nonzeros (W λ of violations(), before q is added).
VecX compliance_times(const LcpProblem& problem, const Eigen::Ref<const VecX>& v);

/// The largest row_residual() over the rows [µm] and the row where it is; NaN (and that row)
/// as soon as one row's residual is not a number. Row -1 for an empty problem.
struct WorstResidual {
  double residual = 0;
  Eigen::Index row = -1;
};
WorstResidual worst_residual(const LcpProblem& problem, const Eigen::Ref<const VecX>& violation,
                             const Eigen::Ref<const VecX>& impulse);

/// An upper bound on the rounding error of the worst row's δ = q + Wλ as computed in double
/// precision [µm]: max_i ε (n_i + 1) (|q_i| + Σ_j |W_ij λ_j|) s_i, n_i the terms of row i. A λ
/// whose residual is not larger than this certifies nothing (huge impulses that cancel).
double violation_roundoff_um(const LcpProblem& problem, const Eigen::Ref<const VecX>& impulse);

/// violations() and violation_roundoff_um() in one pass over W (the subspace steps' trial
/// points need both): writes δ to `violation` and returns the rounding bound [µm].
double violations_with_roundoff(const LcpProblem& problem, const Eigen::Ref<const VecX>& impulse,
                                VecX& violation);

/// The rows of the problem whose W entries, q, residual scale or given λ are not finite.
std::vector<Eigen::Index> non_finite_rows(const LcpProblem& problem,
                                          const Eigen::Ref<const VecX>& impulse);

}  // namespace filosim
