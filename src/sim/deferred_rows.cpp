#include "sim/deferred_rows.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

#include "mechanics/compliance.h"
#include "mechanics/lcp_problem.h"

namespace filosim {

namespace {

// Reorders rows [from, end) so that those with keep(i) come first, both groups in their order,
// and the vectors (one entry per row) with them; returns from + the number kept.
template <class Keep>
Eigen::Index partition_rows(std::vector<ConstraintRow>& rows, std::vector<VecX*> vectors,
                            Eigen::Index from, Keep&& keep) {
  const auto m = static_cast<Eigen::Index>(rows.size());
  std::vector<Eigen::Index> order(static_cast<std::size_t>(m - from));
  std::iota(order.begin(), order.end(), from);
  const auto split = std::stable_partition(order.begin(), order.end(), keep);
  const Eigen::Index kept = from + (split - order.begin());
  if (split == order.end() || split == order.begin()) return kept;  // nothing moves
  std::vector<ConstraintRow> moved;
  moved.reserve(order.size());
  for (const Eigen::Index i : order) moved.push_back(std::move(rows[static_cast<std::size_t>(i)]));
  std::move(moved.begin(), moved.end(), rows.begin() + from);
  for (VecX* v : vectors) {
    const VecX old = v->segment(from, m - from);
    for (std::size_t k = 0; k < order.size(); ++k) {
      (*v)[from + static_cast<Eigen::Index>(k)] = old[order[k] - from];
    }
  }
  return kept;
}

// Where the constraints cannot be met the surfaces give way and the roots stretch, but nothing
// is thrown by forces no cell can exert. A step certified without such forces (cores driven
// into each other) keeps the best λ found.
void cap_impulses(const LcpProblem& problem, double limit, VecX& lambda) {
  double largest = 0;
  for (Eigen::Index i = 0; i < lambda.size(); ++i) {
    largest = std::max(largest, std::abs(lambda[i]) / problem.residual_scale[i]);
  }
  if (largest > limit) lambda *= limit / largest;
}

}  // namespace

Eigen::Index defer_far_rows(std::vector<ConstraintRow>& rows, VecX& start,
                            Eigen::Index first_contact, double defer_violation) {
  assert(start.size() == static_cast<Eigen::Index>(rows.size()));
  return partition_rows(rows, {&start}, first_contact, [&](Eigen::Index i) {
    const ConstraintRow& row = rows[static_cast<std::size_t>(i)];
    return row.kind != ConstraintKind::contact || row.free_violation <= defer_violation ||
           start[i] > 0;
  });
}

double deferred_violation(const ConstraintRow& row, const std::vector<VecX>& velocity_changes,
                          double h) {
  double change = 0;
  for (const ConstraintEntry& e : row.entries) {
    const VecX& dv = velocity_changes[static_cast<std::size_t>(e.component)];
    if (dv.size() > 0) change += e.coefficient * dv[e.dof];
  }
  return row.free_violation + h * change;
}

Eigen::Index admit_deferred_rows(std::vector<ConstraintRow>& rows, VecX& start, VecX& violation,
                                 Eigen::Index in_problem, double defer_violation) {
  assert(start.size() == static_cast<Eigen::Index>(rows.size()) &&
         violation.size() == start.size());
  // The predicate reads the rows' order before the move (partition_rows sorts indices first).
  return partition_rows(rows, {&start, &violation}, in_problem,
                        [&](Eigen::Index i) { return violation[i] <= defer_violation; });
}

DeferredSolution solve_deferring_far_rows(std::vector<ConstraintRow>& rows,
                                          Eigen::Index first_contact, VecX start,
                                          std::span<Component* const> components, double h,
                                          const PgsSettings& pgs, double defer_violation) {
  const auto m = static_cast<Eigen::Index>(rows.size());
  assert(start.size() == m);
  DeferredSolution out;
  out.violation.resize(m);
  Eigen::Index in_problem = defer_far_rows(rows, start, first_contact, defer_violation);
  int sweeps = 0, subspace_iterations = 0;
  for (out.rounds = 1;; ++out.rounds) {
    const std::span<const ConstraintRow> problem_rows(rows.data(),
                                                      static_cast<std::size_t>(in_problem));
    Compliance compliance(problem_rows, components, h);
    const LcpProblem problem = make_lcp_problem(problem_rows, compliance.take_matrix());
    VecX lambda = start.head(in_problem);
    out.result = solve_pgs(problem, pgs, lambda);
    sweeps += out.result.iterations;
    subspace_iterations += out.result.subspace_iterations;
    out.result.iterations = sweeps;
    out.result.subspace_iterations = subspace_iterations;
    if (out.result.outcome == PgsOutcome::not_finite) return out;
    if (!out.result.converged() && in_problem < m) {
      // Only a converged solve is worth checking: the verdict on a step that does not converge
      // or cannot be met is the whole problem's (max_iterations is counted in sweeps of W, and
      // with rows left out each subspace step costs more of them).
      start.head(in_problem) = lambda;
      in_problem = m;
      continue;
    }
    if (out.result.outcome == PgsOutcome::infeasible)
      cap_impulses(problem, pgs.impulse_limit, lambda);
    const std::vector<VecX> dv = compliance.velocity_changes(lambda, components);
    out.violation.head(in_problem) = violations(problem, lambda);
    bool violated = false;
    for (Eigen::Index i = in_problem; i < m; ++i) {
      const ConstraintRow& row = rows[static_cast<std::size_t>(i)];
      out.violation[i] = deferred_violation(row, dv, h);
      violated = violated || row_residual(row.kind, out.violation[i], 0.0, row.residual_scale) >
                                 pgs.threshold_um();
    }
    if (!violated) {
      compliance.apply_velocity_changes(dv, components);
      out.impulse = VecX::Zero(m);
      out.impulse.head(in_problem) = lambda;
      out.deferred = m - in_problem;
      return out;
    }
    start.head(in_problem) = lambda;
    in_problem = out.rounds < max_deferral_rounds
                     ? admit_deferred_rows(rows, start, out.violation, in_problem, defer_violation)
                     : m;
  }
}

}  // namespace filosim
