#include "mechanics/pgs_subspace.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mechanics/dense_cholesky.h"
#include "mechanics/pgs_projected_path.h"

namespace filosim {
namespace {

using Sparse = Eigen::SparseMatrix<double>;

// The Rayleigh quotient of the unit-diagonal W̃ below which a search direction counts as null
// (roundoff in W̃ is ~1e-16 per term).
constexpr double kNullCurvature = 1e-13;
// Solves per step, each releasing at least one contact that the previous one would have pulled
// (the work budget usually ends the step first).
constexpr int kRounds = 64;
// Active sets up to this size are solved directly (dense Cholesky of the scaled block, a few
// MB and at most about a second); larger ones by conjugate gradients.
constexpr Eigen::Index kDirectRows = 3000;
// The direct solve's shift of the unit-diagonal block (solve_active_direct).
constexpr double kRegularization = 1e-8;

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

// The same solve by a dense Cholesky factorisation, for active sets of up to kDirectRows. With
// redundant rows (a contact patch where every pair of nearby triangles is a row) W_AA is
// singular and conjugate gradients on it crawl: the patch's smooth kernel spreads the spectrum
// over many orders. Here the scaled block M = D W_AA D (unit diagonal, D = diag^(−1/2)) is
// factored once with a small shift ε, and the correction is refined, y ← y + (M + εI)⁻¹ r, the
// proximal-point iteration: components along eigenvalues μ ≫ ε converge by ε/(μ + ε) per
// refinement, those in the null space of M (redundant rows) stay where the warm start left
// them, so λ_A moves as little as the equations allow. Work is counted in sweeps of the whole
// problem (about nnz(W) multiply-adds each): the factorisation k³/6 multiply-adds, each
// refinement 2k². False if the budget cannot pay for the factorisation, if the shifted block is
// not positive definite (rounding), if a number is not finite or if the equations cannot be met
// in a way that releases a contact (below); the caller then falls back to conjugate gradients.
bool solve_active_direct(const LcpProblem& problem, const std::vector<Eigen::Index>& active,
                         const VecX& diag, double threshold_um, int budget, const VecX& impulse,
                         const VecX& violation, VecX& target, int& iterations) {
  const Sparse& w = problem.compliance;
  const auto a = static_cast<Eigen::Index>(active.size());
  // Work in sweeps, each about nnz(W) multiply-adds.
  const double sweep = static_cast<double>(std::max<Eigen::Index>(w.nonZeros(), 1));
  const auto cost = [&](double multiply_adds) {
    return static_cast<int>(std::ceil(multiply_adds / sweep));
  };
  const int factor_cost = cost(static_cast<double>(a) * a * a / 6);
  const int refine_cost = cost(2.0 * static_cast<double>(a) * a);
  if (factor_cost >= budget) return false;
  std::vector<Eigen::Index> position(static_cast<std::size_t>(problem.size()), -1);
  for (Eigen::Index k = 0; k < a; ++k) position[active[k]] = k;
  VecX scale(a), limit(a), b(a);
  for (Eigen::Index k = 0; k < a; ++k) {
    scale[k] = 1 / std::sqrt(diag[active[k]]);
    limit[k] = 0.1 * threshold_um / problem.residual_scale[active[k]];
    b[k] = -scale[k] * violation[active[k]];  // M y = b gives δ_A = 0 for λ_A + D y
  }
  MatX m = MatX::Zero(a, a);
  for (Eigen::Index k = 0; k < a; ++k) {
    for (Sparse::InnerIterator it(w, active[k]); it; ++it) {
      const Eigen::Index l = position[it.row()];
      if (l >= 0) m(l, k) = scale[l] * it.value() * scale[k];
    }
  }
  MatX shifted = m;
  shifted.diagonal().array() += kRegularization;
  DenseCholesky llt;
  if (!llt.factorize(std::move(shifted))) return false;
  iterations += factor_cost;
  // Refined until the active rows' violations stop shrinking: at rounding (which also gives λ
  // to its last digits), or where part of −δ_A lies outside the range of W_AA. That is common
  // and harmless when two redundant pressed rows have different free gaps: both cannot be
  // closed, f falls without bound along a null direction d (W d = 0) that raises one impulse and
  // lowers the other, and the shifted solve moves far along it. That is the right way to go:
  // the caller steps towards the target only until the first contact lets go, the one of the
  // pair that the solution leaves open. (f does not rise on that segment: each refinement is a
  // proximal step, y ← argmin f + ε/2 |y − y_old|² in the scaled space, so f at the target is at
  // most its starting value, and f is convex along the segment.) A null direction that lowers no
  // contact's impulse is the signature of an infeasible problem instead: following it would bury
  // the sweeps' growth of λ that proves infeasibility (lcp_certificate.h) under a jump, so that
  // case is left to conjugate gradients, which stop on a null direction.
  VecX y = VecX::Zero(a), r = b, last = VecX::Zero(a);
  const auto worst = [&] {  // max |δ_i| / limit_i over the active rows; δ_A = −r / D
    return r.cwiseQuotient(scale).cwiseAbs().cwiseQuotient(limit).maxCoeff();
  };
  double previous = std::numeric_limits<double>::infinity(), now = worst();
  while (now > 0 && now < 0.5 * previous && iterations + refine_cost <= budget) {
    last = llt.solve(r);
    y += last;
    r = b - m * y;
    iterations += refine_cost;
    previous = now;
    now = worst();
  }
  if (!y.allFinite()) return false;
  if (now > 1.0) {  // not solved: does the last increment, mostly along the null space, release?
    double lowest = 0, largest = 0;
    for (Eigen::Index k = 0; k < a; ++k) {
      const double d = scale[k] * last[k];
      largest = std::max(largest, std::abs(d));
      if (problem.kinds[active[k]] == ConstraintKind::contact) lowest = std::min(lowest, d);
    }
    if (!(lowest < -1e-6 * largest)) return false;
  }
  target = impulse;
  for (Eigen::Index k = 0; k < a; ++k) target[active[k]] += scale[k] * y[k];
  return true;
}

// How far f at `candidate` may lie above f0 by rounding alone.
double f_rounding(const LcpProblem& problem, double f0, double f, const VecX& candidate) {
  return 64 * std::numeric_limits<double>::epsilon() *
         (std::abs(f0) + std::abs(f) + candidate.cwiseAbs().dot(problem.free_violation.cwiseAbs()));
}

// Moves to `candidate` if it does not raise f above f0 (beyond the rounding of f: close to the
// solution f changes by less than its last bit) and lowers the worst residual below r0. A
// candidate whose δ cannot be computed to the tolerance (impulses that cancel, as along the
// null direction of an infeasible problem) proves nothing and is refused. The rounding of δ,
// a second pass over W, is asked only of a candidate that passes the rest: most candidates on
// a projected path do not (6420 of 8221 in the two-cell paper scene compressed to 36 frames).
bool take_if_better(const LcpProblem& problem, double threshold_um, const VecX& candidate,
                    double f0, double r0, VecX& impulse, VecX& violation) {
  VecX delta = violations(problem, candidate);
  const double f = objective(problem, candidate, delta);
  if (!(f <= f0 + f_rounding(problem, f0, f, candidate)) ||
      !(worst_residual(problem, delta, candidate).residual < r0)) {
    return false;
  }
  if (violation_roundoff_um(problem, candidate) > threshold_um) return false;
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
    const bool direct =
        static_cast<Eigen::Index>(active.size()) <= kDirectRows &&
        solve_active_direct(problem, active, diag, threshold_um, budget - step.cg_iterations,
                            impulse, violation, target, step.cg_iterations);
    if (!direct && !solve_active(problem, active, diag, threshold_um, budget - step.cg_iterations,
                                 impulse, violation, target, step.cg_iterations)) {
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
    // Releasing one contact per solve is slow where the sweeps left dozens pressed that the
    // solution leaves open (a redundant patch). First try the projected path beyond the first
    // release, halving from the target towards it: a point there that does not raise f releases
    // every contact that has crossed zero at once (a projected search, each try costing the
    // columns of W of the contacts it clamps: ProjectedPath). Only towards a direct solve's target:
    // conjugate gradients stopped on a null direction may leave one that f falls along without
    // bound (an infeasible problem), and a jump along it would bury the growth of λ that proves
    // infeasibility.
    bool released_many = false;
    if (direct && 0.5 > t) {
      ProjectedPath path(problem, impulse, violation, direction);
      VecX candidate, delta;  // reused from point to point
      for (double s = 0.5; s > t && step.cg_iterations < budget; s *= 0.5) {
        ++step.cg_iterations;
        path.at(s, candidate, delta);
        // Most points raise f (the test below, on the path's δ); the one that does not is
        // taken only if it passes again on its own exact δ.
        const double f = objective(problem, candidate, delta);
        if (!(f <= f0 + f_rounding(problem, f0, f, candidate))) continue;
        if (take_if_better(problem, threshold_um, candidate, f0,
                           std::numeric_limits<double>::infinity(), impulse, violation)) {
          released_many = true;
          break;
        }
      }
    }
    if (released_many) {
      step.accepted = true;
      continue;
    }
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
