#include "mechanics/pgs_projected_path.h"

#include <cassert>

namespace filosim {
namespace {

using Sparse = Eigen::SparseMatrix<double>;

}  // namespace

ProjectedPath::ProjectedPath(const LcpProblem& problem, const VecX& impulse, const VecX& violation,
                             const VecX& direction)
    : problem_(problem),
      impulse_(impulse),
      violation_(violation),
      direction_(direction),
      w_direction_(compliance_times(problem, direction)),
      clamped_impulse_(VecX::Zero(problem.size())),
      clamped_direction_(VecX::Zero(problem.size())),
      clamped_(static_cast<std::size_t>(problem.size()), 0) {
  assert(impulse.size() == problem.size() && violation.size() == problem.size() &&
         direction.size() == problem.size());
}

void ProjectedPath::at(double s, VecX& point, VecX& violation) {
  point = impulse_ + s * direction_;
  for (Eigen::Index c = 0; c < point.size(); ++c) {
    if (problem_.kinds[c] != ConstraintKind::contact) continue;
    const bool clamp = point[c] < 0;
    if (clamp != static_cast<bool>(clamped_[static_cast<std::size_t>(c)])) {
      const double sign = clamp ? 1.0 : -1.0;
      for (Sparse::InnerIterator it(problem_.compliance, c); it; ++it) {
        clamped_impulse_[it.row()] += sign * it.value() * impulse_[c];
        clamped_direction_[it.row()] += sign * it.value() * direction_[c];
      }
      clamped_[static_cast<std::size_t>(c)] = clamp;
    }
    if (clamp) point[c] = 0;
  }
  violation = violation_ + s * w_direction_ - clamped_impulse_ - s * clamped_direction_;
}

}  // namespace filosim
