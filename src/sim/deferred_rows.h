#pragma once
// Contact rows left out of a step's constraint problem while they are far from touching, and
// checked at the correction instead (docs/architecture.md, "Response").
//
// Every pair within solver.alarm_distance gets a contact row, and most of them never press: in
// the two-cell paper scene 87 % of the contact rows have a free gap above 0.02 µm, and 0.1 % of
// those carry an impulse. Each row in W costs its share of the compliance (a pass over the rest
// compliance per node it touches), of W's entries and of every sweep. So a contact row whose
// free violation (gap less contact_distance) exceeds solver.defer_margin, and that its warm start
// does not press, starts outside the problem. After the problem of the others is solved, each
// such row is evaluated at the correction that solution makes, δ = δ_free + h H Δv (the row's
// own definition, constraint_row.h): if none is violated beyond the solver's tolerance, λ = 0
// with δ ≥ 0 completes a solution of the whole problem (the same tolerance as every other row),
// and the correction is applied. Otherwise every deferred row that the correction brought
// within that margin joins the problem and it is solved again from its last λ; after
// max_deferral_rounds rounds the rest joins too, so a step ends with a solution of all its rows.
// A solve that does not converge (max_iterations, infeasible) with rows left out is done again
// with every row: the verdict on such a step is the whole problem's, as without deferral.
//
//   DeferredSolution s = solve_deferring_far_rows(rows, first_contact, warm_start, components,
//                                                 h, pgs, solver.defer_margin);
//   // rows reordered: s.impulse[i], s.violation[i] belong to rows[i]
#include <span>
#include <vector>

#include "common/types.h"
#include "mechanics/component.h"
#include "mechanics/constraint_row.h"
#include "mechanics/pgs.h"

namespace filosim {

/// After this many rounds with rows deferred, a step's problem takes all its rows.
inline constexpr int max_deferral_rounds = 3;

struct DeferredSolution {
  /// The last solve's result (its rows the first of `rows`), with the sweeps and subspace
  /// iterations of every solve the step took.
  PgsResult result;
  VecX impulse;               ///< λ per row, 0 for the rows left out [pN·s per row unit]
  VecX violation;             ///< δ per row after the correction [row unit]
  Eigen::Index deferred = 0;  ///< rows left out of the last solve (the last of `rows`)
  int rounds = 0;             ///< solves taken
};

/// The step's response: W of the rows in the problem (mechanics/compliance.h), projected
/// Gauss–Seidel from `start` (one entry per row), the check of the deferred rows, again with
/// rows admitted while one is violated, then the correction applied to every component. Rows
/// before first_contact (the roots) are always in the problem; `rows` is reordered, the rows of
/// the last problem first. A step that cannot be met (infeasible) goes on with its impulses
/// scaled down, all by one factor, until no row carries more than pgs.impulse_limit. When a
/// number is not finite (result.outcome not_finite) nothing is applied.
DeferredSolution solve_deferring_far_rows(std::vector<ConstraintRow>& rows,
                                          Eigen::Index first_contact, VecX start,
                                          std::span<Component* const> components, double h,
                                          const PgsSettings& pgs, double defer_violation);

/// Reorders the rows from `first_contact` on (stably) so that the contact rows that start in
/// the problem (free violation ≤ defer_violation, or a positive starting impulse) come before
/// those deferred; `start` (the starting impulse, one entry per row) is reordered with them.
/// Returns the number of rows in the problem, the rows before first_contact included.
Eigen::Index defer_far_rows(std::vector<ConstraintRow>& rows, VecX& start,
                            Eigen::Index first_contact, double defer_violation);

/// A row's δ = δ_free + h Σ H Δv at the components' velocity changes (indexed by component; an
/// empty vector is a component that no row of the problem touched: Δv = 0).
double deferred_violation(const ConstraintRow& row, const std::vector<VecX>& velocity_changes,
                          double h);

/// Moves the deferred rows [in_problem, end) whose violation at the last correction is
/// ≤ defer_violation into the problem, keeping both groups' order; `start` and `violation`
/// (one entry per row) move with them. Returns the new number of rows in the problem.
Eigen::Index admit_deferred_rows(std::vector<ConstraintRow>& rows, VecX& start, VecX& violation,
                                 Eigen::Index in_problem, double defer_violation);

}  // namespace filosim
