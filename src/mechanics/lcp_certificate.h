#pragma once
// Proof that a step's LCP (lcp_problem.h) cannot be solved (docs/architecture.md, "Response": cores
// driven into each other, a filopodium trapped).
//
// Take any direction d with d ≥ 0 on the contact rows and write r = W d. For every λ,
//     dᵀδ = qᵀd + rᵀλ,
// while a λ that meets the stopping rule (every row's residual ≤ τ, row_residual()) has
// dᵀδ ≥ −τ ‖S⁻¹d‖₁ (S = diag(residual scale)), because d_i δ_i ≥ −|d_i| τ / s_i row by row. With
// |rᵀλ| ≤ ‖S r‖₁ max_i |λ_i|/s_i this gives
//     max_i |λ_i| / s_i  ≥  (−qᵀd − τ ‖S⁻¹d‖₁) / ‖S r‖₁,
// a lower bound on the impulse [pN·s, force × h] that some row would need. When W d = 0 it is
// infinite: no λ at all meets the rule, and the rows would be violated by at least
// −qᵀd / ‖S⁻¹d‖₁ [µm]. The rows where d is not small are the ones involved (hence the
// components and cells to name).
//
// "W d = 0" is judged against roundoff, row by row: the cancellation
//     ρ = max_i |(W d)_i| / (|W| |d|)_i
// is 0 for an exact null direction, about machine epsilon for one computed in floating point,
// and 1 where nothing cancels; it is invariant under a diagonal rescaling of the rows. A
// tolerance on ρ rather than on an eigenvalue of the scaled W matters at cell scale: there W
// legitimately spans many orders (a soft rigid mode next to elastic ones), and a direction that
// sees only the elastic part is small, not null. Candidate directions come from the solver
// (pgs.h): the growth of λ over a window of sweeps, and the null vectors of equality blocks.
#include <limits>
#include <vector>

#include "common/types.h"
#include "mechanics/lcp_problem.h"

namespace filosim {

struct CertificateSettings {
  double threshold_um = 0;  ///< the stopping rule's τ = tolerance × contact_distance [µm]
  /// ρ at or below which W d counts as zero (roundoff: ~1e-16 × the terms summed).
  double null_tolerance = 1e-12;
  /// Impulses above this per row (|λ_i| / s_i) [pN·s] count as unattainable; +∞: only a
  /// W d = 0 proves infeasibility.
  double impulse_limit = std::numeric_limits<double>::infinity();
};

struct InfeasibilityCertificate {
  bool proves_infeasible = false;
  VecX direction;                  ///< d, ≥ 0 on contact rows, qᵀd < 0
  double cancellation = 1;         ///< ρ, see above (0: W d = 0 exactly)
  double impulse_lower_bound = 0;  ///< max_i |λ_i|/s_i ≥ this for any λ meeting the rule [pN·s]
  double unavoidable_residual_um = 0;  ///< −qᵀd / ‖S⁻¹d‖₁: the violation left if W d = 0 [µm]
  std::vector<Eigen::Index> rows;  ///< rows where |d_i|/s_i ≥ 1e-3 of its largest, ascending
};

/// Evaluates the candidate direction d (projected to d ≥ 0 on contacts; its sign is flipped
/// first if that makes qᵀd negative and d has no contact part). Returns a certificate with
/// proves_infeasible = false when d shows nothing (qᵀd ≥ 0 after projection, or the demand
/// −qᵀd does not exceed what the tolerance forgives).
InfeasibilityCertificate evaluate_certificate(const LcpProblem& problem,
                                              const Eigen::Ref<const VecX>& direction,
                                              const CertificateSettings& settings);

}  // namespace filosim
