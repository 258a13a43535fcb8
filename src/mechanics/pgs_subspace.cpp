#include "mechanics/pgs_subspace.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace filosim {
namespace {

using Sparse = Eigen::SparseMatrix<double>;

// The Rayleigh quotient of the unit-diagonal W̃ below which a search direction counts as null
// (roundoff in W̃ is ~1e-16 per term).
constexpr double kNullCurvature = 1e-13;
// Solves per step: each releases at least one contact that the previous one would have pulled.
constexpr int kRounds = 4;

// The rows solved as equations: equalities and pressed contacts, if W has a diagonal there
// (a row without compliance cannot move and is left as it is).
std::vector<Eigen::Index> active_rows(const LcpProblem& p, const VecX& impulse, const VecX& diag) {
  std::vector<Eigen::Index> active;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const bool pressed = p.kinds[i] == ConstraintKind::equality || impulse[i] > 0;
    if (pressed && diag[i] > 0) active.push_back(i);
  }
  return active;
}

// out_A = W_AA v_A, with v and out indexed like `active`; `full` is an m-sized scratch vector.
void multiply_active(const Sparse& w, const std::vector<Eigen::Index>& active,
                     const std::vector<char>& in_active, const VecX& v, VecX& full, VecX& out) {
  for (Eigen::Index i : active) full[i] = 0;
  for (std::size_t k = 0; k < active.size(); ++k) {
    for (Sparse::InnerIterator it(w, active[k]); it; ++it) {
      if (in_active[it.row()]) full[it.row()] += it.value() * v[k];
    }
  }
  for (std::size_t k = 0; k < active.size(); ++k) out[k] = full[active[k]];
}

double objective(const LcpProblem& p, const VecX& impulse, const VecX& violation) {
  return 0.5 * impulse.dot(violation + p.free_violation);  // ½ λᵀWλ + qᵀλ
}

VecX projected(const LcpProblem& p, VecX impulse) {
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (p.kinds[i] == ConstraintKind::contact) impulse[i] = std::max(impulse[i], 0.0);
  }
  return impulse;
}

// Jacobi-preconditioned conjugate gradients on W_AA x = −q_A (the other rows' λ are 0 or have
// no compliance), from x = λ_A: the residual is −δ_A, so the active rows' violations are known
// at every iteration and the solve stops when they are all within a tenth of τ. `target` is λ
// with λ_A replaced by x. False if a number is not finite.
bool solve_active(const LcpProblem& problem, const std::vector<Eigen::Index>& active,
                  const VecX& diag, double threshold_um, int budget, const VecX& impulse,
                  const VecX& violation, VecX& target, int& iterations) {
  const Sparse& w = problem.compliance;
  const auto a = static_cast<Eigen::Index>(active.size());
  std::vector<char> in_active(static_cast<std::size_t>(problem.size()), 0);
  for (Eigen::Index i : active) in_active[i] = 1;
  VecX x(a), r(a), diag_active(a), limit(a);
  for (Eigen::Index k = 0; k < a; ++k) {
    x[k] = impulse[active[k]];
    r[k] = -violation[active[k]];
    diag_active[k] = diag[active[k]];
    limit[k] = 0.1 * threshold_um / problem.residual_scale[active[k]];
  }
  VecX z = r.cwiseQuotient(diag_active), p = z, wp(a), full(problem.size());
  double rz = r.dot(z);
  const int max_iterations = std::min(static_cast<int>(2 * a + 10), budget);
  for (int it = 0; it < max_iterations && (r.cwiseAbs().array() > limit.array()).any(); ++it) {
    multiply_active(w, active, in_active, p, full, wp);
    const double curvature = p.dot(wp);
    // p (nearly) in W's null space, relative to W's diagonal: nothing more to gain along it.
    if (!(curvature > kNullCurvature * p.cwiseAbs2().dot(diag_active))) break;
    const double alpha = rz / curvature;
    x += alpha * p;
    r -= alpha * wp;
    ++iterations;
    z = r.cwiseQuotient(diag_active);
    const double rz_next = r.dot(z);
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
  if (!x.allFinite()) return false;
  target = impulse;
  for (Eigen::Index k = 0; k < a; ++k) target[active[k]] = x[k];
  return true;
}

// Moves to `candidate` if it does not raise f above f0 (beyond the rounding of f: close to the
// solution f changes by less than its last bit) and lowers the worst residual below r0. A
// candidate whose δ cannot be computed to the tolerance (impulses that cancel, as along the
// null direction of an infeasible problem) proves nothing and is refused.
bool take_if_better(const LcpProblem& problem, double threshold_um, const VecX& candidate,
                    double f0, double r0, VecX& impulse, VecX& violation) {
  if (violation_roundoff_um(problem, candidate) > threshold_um) return false;
  VecX delta = violations(problem, candidate);
  const double f = objective(problem, candidate, delta);
  const double rounding =
      64 * std::numeric_limits<double>::epsilon() *
      (std::abs(f0) + std::abs(f) + candidate.cwiseAbs().dot(problem.free_violation.cwiseAbs()));
  if (!(f <= f0 + rounding) || !(worst_residual(problem, delta, candidate).residual < r0)) {
    return false;
  }
  impulse = candidate;
  violation = std::move(delta);
  return true;
}

}  // namespace

SubspaceStep subspace_step(const LcpProblem& problem, double threshold_um, int budget,
                           VecX& impulse, VecX& violation) {
  SubspaceStep step;
  const VecX diag = problem.compliance.diagonal();
  for (int round = 0; round < kRounds && step.cg_iterations < budget; ++round) {
    const std::vector<Eigen::Index> active = active_rows(problem, impulse, diag);
    if (active.empty()) break;
    VecX target;
    if (!solve_active(problem, active, diag, threshold_um, budget - step.cg_iterations, impulse,
                      violation, target, step.cg_iterations)) {
      break;
    }
    const double f0 = objective(problem, impulse, violation);
    const double r0 = worst_residual(problem, violation, impulse).residual;
    // The subspace minimiser itself, if λ ≥ 0 holds there or its projection still helps.
    if (take_if_better(problem, threshold_um, projected(problem, target), f0, r0, impulse,
                       violation)) {
      step.accepted = true;
      break;
    }
    // Otherwise go towards it until the first pressed contact lets go (f is convex along the
    // segment and lower at its end, so it does not rise on the way), release that contact, and
    // solve again on the smaller set.
    const VecX direction = target - impulse;
    double t = 1;
    for (Eigen::Index i : active) {
      if (problem.kinds[i] == ConstraintKind::contact && direction[i] < 0) {
        t = std::min(t, impulse[i] / -direction[i]);
      }
    }
    if (!(t > 0 && t < 1)) break;
    VecX boundary = projected(problem, impulse + t * direction);
    for (Eigen::Index i : active) {
      if (problem.kinds[i] == ConstraintKind::contact &&
          impulse[i] + t * direction[i] <= 1e-12 * std::abs(impulse[i])) {
        boundary[i] = 0;
      }
    }
    if (!take_if_better(problem, threshold_um, boundary, f0,
                        std::numeric_limits<double>::infinity(), impulse, violation)) {
      break;
    }
    step.accepted = true;
  }
  return step;
}

}  // namespace filosim
