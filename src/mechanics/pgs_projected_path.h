#pragma once
// The points of a projected path P(λ + s d) for decreasing s and their δ = q + W P(λ + s d), as
// the subspace step's projected search tries them (pgs_subspace.cpp).
//
// W P(λ + s d) = W λ + s W d − Σ_c W_c (λ_c + s d_c) over the contacts c that the projection
// clamps (λ_c + s d_c < 0). The sums Σ W_c λ_c and Σ W_c d_c are kept over the clamped set,
// which only shrinks as s does, so a whole path costs one product W d over d's nonzeros and
// each clamped contact's column of W once, and a point O(m) beyond that, where a fresh δ per
// point was a pass over W's columns of its nonzero impulses (the three-cell paper scene's
// products with W fell from 11.1 to 4.8 % of its samples, the path's own work 1.5 %; docs/
// performance.md). Its δ differs from a fresh product's only by rounding: a point that is to
// be taken is checked again on its own exact δ, so the search takes the steps it took before.
#include <vector>

#include "common/types.h"
#include "mechanics/lcp_problem.h"

namespace filosim {

class ProjectedPath {
 public:
  /// `violation` is δ at `impulse`; λ, δ and d are held by reference and must not change while
  /// the path is in use.
  ProjectedPath(const LcpProblem& problem, const VecX& impulse, const VecX& violation,
                const VecX& direction);

  /// The point at s and its δ; s must not grow from one call to the next.
  void at(double s, VecX& point, VecX& violation);

 private:
  const LcpProblem& problem_;
  const VecX& impulse_;
  const VecX& violation_;
  const VecX& direction_;
  const VecX w_direction_;
  VecX clamped_impulse_, clamped_direction_;  ///< Σ W_c λ_c, Σ W_c d_c over the clamped set
  std::vector<char> clamped_;                 ///< per row: in the clamped set
};

}  // namespace filosim
