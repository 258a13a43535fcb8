#pragma once
// One projected Gauss–Seidel sweep over the rows of a mixed LCP (lcp_problem.h), the inner loop
// of solve_pgs() (pgs.h). The rows of an equality block are one unit, updated together through
// the pseudo-inverse of their diagonal block of W, taken in the scaled space where the block has
// unit diagonal (W_BB⁺ = D (D W_BB D)⁺ D, D = diag(W_BB)^(−1/2)) so that its rank cut does not
// depend on the rows' units; a contact row is updated alone and projected to λ ≥ 0.
#include <vector>

#include "common/types.h"
#include "mechanics/lcp_problem.h"

namespace filosim {

// One Gauss–Seidel unit: a contact row, a lone equality row or an equality block.
struct GaussSeidelUnit {
  std::vector<Eigen::Index> rows;  ///< ascending
  bool contact = false;
  MatX inverse;                       ///< W_BB⁺, the pseudo-inverse of the diagonal block
  std::vector<VecX> null_directions;  ///< physical directions over `rows` with W_BB d = 0
};

/// The units in the order of their first row, each with its pseudo-inverse and null space
/// (eigenvalues of the scaled block at or below rank_tolerance; a row with W_ii ≤ 0 is null).
std::vector<GaussSeidelUnit> make_gauss_seidel_units(const LcpProblem& problem,
                                                     double rank_tolerance);

/// One sweep with over-relaxation ω; δ = q + Wλ is kept current column by column.
void gauss_seidel_sweep(const std::vector<GaussSeidelUnit>& units,
                        const Eigen::SparseMatrix<double>& w, double omega, VecX& impulse,
                        VecX& violation);

}  // namespace filosim
