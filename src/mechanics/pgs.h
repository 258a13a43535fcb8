#pragma once
// Projected Gauss–Seidel on the step's mixed LCP (lcp_problem.h; paper Sect. 2.3 after eq. 4;
// docs/architecture.md, "Response").
//
// One sweep visits the rows in order; the rows of an equality block (the 3 or 6 rows of a root)
// are one unit, updated together by the pseudo-inverse of their diagonal block of W, a contact
// row is updated alone and projected to λ ≥ 0. δ = q + Wλ is kept current column by column
// and recomputed exactly every check_interval sweeps and before convergence is declared.
//
// Scale: W's diagonal spans many orders at cell scale (docs/architecture.md, "Scale warning").
// Gauss–Seidel iterates are invariant under a diagonal rescaling of the rows (λ_i ← λ_i/s_i,
// W ← S W S), so the sweep itself is unaffected; what is not invariant is every threshold, and
// those are scale-free: the rank of a block's pseudo-inverse is cut in the scaled space where
// W̃ = D W D has unit diagonal (D = diag(W)^(−1/2)), and an infeasibility certificate judges
// W d = 0 row by row against the terms summed (lcp_certificate.h).
//
// Between sweeps, a subspace-minimisation step (pgs_subspace.h) solves the rows the sweeps have
// made active as equations, which takes the solver through the conditioning that stalls
// Gauss–Seidel alone (soft modes held only by a small mass). It is taken as soon as a sweep
// leaves the set of pressed contacts unchanged, and at least every subspace_interval sweeps; an
// interval whose step does not halve the best residual doubles. Its conjugate gradients are
// preconditioned by diag(W) and its direct solves work on the unit-diagonal block, so they too
// are invariant under the rescaling above.
//
// Stops when every row's residual (row_residual()) is ≤ tolerance × contact_distance, when a
// certificate (lcp_certificate.h) proves that no λ can meet that rule, at max_iterations (sweeps
// and subspace conjugate-gradient iterations together: each is about one product with W, so the
// limit bounds a step's time), or when a number is not finite. The λ left in `impulse` is the
// last iterate in every case. An impulse limit (solver.max_contact_force) makes a step whose
// solution, or last iterate, needs more than it on some row infeasible too: near a trap (a
// filopodium squeezed between surfaces that barely give) W d is small rather than zero, the
// certificate's bound stays far below the forces the iterates reach, and only a limit on the
// forces themselves says that the step cannot be met.
//
// One step of the constraint layer, as the stepper uses it:
//     Compliance compliance(rows, components, h);            // W = h Σ H_c A_c⁻¹ H_cᵀ
//     LcpProblem problem = make_lcp_problem(rows, compliance.matrix());
//     VecX lambda = memory.starting_impulse(rows);            // warm start by key
//     PgsResult result = solve_pgs(problem, settings, lambda);
//     // report result; if infeasible: components_of(rows, result.involved_rows)
//     compliance.apply_correction(lambda, components);        // x = x_free + h A⁻¹Hᵀλ
//     memory.remember(rows, lambda);
//     VecX after = violations(problem, lambda);               // δ after the correction
#include <limits>
#include <vector>

#include "common/types.h"
#include "mechanics/lcp_certificate.h"
#include "mechanics/lcp_problem.h"

namespace filosim {

struct PgsSettings {
  double tolerance = 1e-6;            ///< solver.tolerance, dimensionless, > 0
  double contact_distance_um = 0.01;  ///< solver.contact_distance [µm], > 0
  int max_iterations = 1000;  ///< solver.max_iterations: sweeps + subspace CG iterations, >= 0
  double relaxation = 1.0;    ///< over-relaxation ω of each update, in (0, 2)
  int check_interval = 10;    ///< sweeps between infeasibility checks and exact δ, >= 1
  /// The most sweeps between subspace-minimisation steps (pgs_subspace.h; doubling while they
  /// do not halve the residual), >= 0; 0: plain PGS, the paper's method.
  int subspace_interval = 5;
  double null_tolerance = 1e-12;  ///< see CertificateSettings
  /// Eigenvalues of a scaled equality block (unit diagonal) at or below this are its null
  /// space: dropped from its pseudo-inverse and tested as infeasibility certificates.
  double block_rank_tolerance = 1e-12;
  /// The most impulse one row may carry, |λ_i| / s_i [pN·s] (solver.max_contact_force × h): a
  /// certificate whose lower bound exceeds it proves infeasibility (CertificateSettings), and
  /// so does a solution, or the last iterate at max_iterations, that exceeds it on some row
  /// (those rows are then the ones involved). +∞: only W d = 0 proves infeasibility.
  double impulse_limit = std::numeric_limits<double>::infinity();

  double threshold_um() const { return tolerance * contact_distance_um; }
};

enum class PgsOutcome {
  converged,       ///< every row's residual ≤ threshold
  max_iterations,  ///< stopped at the sweep limit, not converged (counted, reported)
  infeasible,      ///< no λ within impulse_limit meets the rule: a certificate or λ shows it
  not_finite,      ///< NaN or Inf in W, δ_free, the residual scales or λ (rows named)
};

const char* to_string(PgsOutcome o);

struct PgsResult {
  PgsOutcome outcome = PgsOutcome::max_iterations;
  int iterations = 0;              ///< sweeps done
  int subspace_steps = 0;          ///< subspace-minimisation steps accepted
  int subspace_iterations = 0;     ///< their conjugate-gradient iterations (each ≈ one sweep)
  double initial_residual_um = 0;  ///< the worst row residual at the starting λ [µm]
  double residual_um = 0;          ///< the worst row residual at exit, δ recomputed exactly [µm]
  /// The rounding error that residual_um may carry (violation_roundoff_um()) [µm]: convergence
  /// needs residual + roundoff ≤ threshold, so a residual of 0 with a roundoff above the
  /// threshold (impulses that cancel) is not a solution.
  double roundoff_um = 0;
  Eigen::Index worst_row = -1;  ///< where residual_um is; -1 for an empty problem
  /// infeasible: the rows beyond impulse_limit, else the certificate's rows; not_finite: the
  /// rows with a non-finite number.
  std::vector<Eigen::Index> involved_rows;
  /// The last certificate evaluated (for infeasible, the proof; for max_iterations, the best
  /// evidence: its impulse_lower_bound says how large λ would have to become).
  InfeasibilityCertificate certificate;

  /// infeasible because λ exceeds impulse_limit (not by a certificate).
  bool beyond_impulse_limit = false;

  bool converged() const { return outcome == PgsOutcome::converged; }
};

/// Solves `problem` starting from `impulse` (m entries: the warm start, e.g. the last step's λ
/// of persisting rows and 0 elsewhere; contact entries below 0 are raised to 0; an empty vector
/// starts from 0). On return `impulse` holds the last iterate.
PgsResult solve_pgs(const LcpProblem& problem, const PgsSettings& settings, VecX& impulse);

}  // namespace filosim
