#pragma once
// The subspace-minimisation step of PGS (Silcowitz, Niebe & Erleben, "Projected Gauss–Seidel
// subspace minimization for interactive rigid body dynamics", GRAPP 2010), used by solve_pgs().
//
// Gauss–Seidel finds the active set quickly but converges on it at a rate set by the
// conditioning of W, which at cell scale can be hopeless (a pinned filopodium's hinge mode next
// to its bending modes: docs/architecture.md, "Scale warning"). Once the sweeps have settled which
// rows are active (equalities, and contacts with λ > 0), this step solves those rows as
// equations, W_AA λ_A = −q_A with the others fixed, by conjugate gradients preconditioned with
// diag(W) (conjugate gradients resolves a few soft modes in a few iterations, whatever their
// scale), or, for up to a few thousand active rows, directly by a dense Cholesky factorisation
// of the scaled block with a small shift and refinement: a contact patch between two bodies
// makes W_AA singular (redundant rows) with a spectrum that conjugate gradients crawl through.
// The solution is taken if it lowers both the problem's quadratic
// f(λ) = ½ λᵀWλ + qᵀλ and the worst row residual once projected to λ ≥ 0. If it would pull a
// contact (λ < 0), the step goes only as far as the first contact to let go, which does not
// raise f (f is convex along the segment and lower at its end); that contact leaves the set and
// the rows left are solved again (a primal active-set step); before that, points on the
// projected path towards the target are tried, which release many such contacts at once. PGS
// sweeps lower f
// too, so the combination never undoes the sweeps' progress; asking for a lower residual before
// jumping keeps the step from running off along the null direction of an infeasible problem
// (where f has no minimum and the residual cannot drop), which would bury the growth that proves
// infeasibility (lcp_certificate.h) under roundoff.
#include "common/types.h"
#include "mechanics/lcp_problem.h"

namespace filosim {

struct SubspaceStep {
  bool accepted = false;  ///< λ changed (and f decreased)
  int cg_iterations = 0;  ///< conjugate-gradient iterations spent
};

/// One step from `impulse` with its exact `violation` = q + Wλ; both are updated when the step
/// is accepted. `threshold_um` is the stopping rule's τ: the solve stops once every active row's
/// residual is below a tenth of it. The work, counted in `cg_iterations` in units of one sweep
/// (the caller's sweep limit counts them), is at most `budget`: a conjugate-gradient iteration
/// (a product with W_AA) counts one, at most 2|A| + 10 per solve; a direct solve counts its
/// multiply-adds over nnz(W); each point tried on the projected path counts one.
SubspaceStep subspace_step(const LcpProblem& problem, double threshold_um, int budget,
                           VecX& impulse, VecX& violation);

}  // namespace filosim
