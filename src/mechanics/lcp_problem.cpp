#include "mechanics/lcp_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace filosim {

LcpProblem make_lcp_problem(std::span<const ConstraintRow> rows,
                            const Eigen::SparseMatrix<double>& compliance) {
  const auto m = static_cast<Eigen::Index>(rows.size());
  if (compliance.rows() != m || compliance.cols() != m) {
    throw std::invalid_argument("make_lcp_problem: W is not rows × rows");
  }
  LcpProblem p;
  p.compliance = compliance;
  p.free_violation.resize(m);
  p.residual_scale.resize(m);
  p.kinds.reserve(rows.size());
  p.blocks.reserve(rows.size());
  for (Eigen::Index i = 0; i < m; ++i) {
    p.free_violation[i] = rows[i].free_violation;
    p.residual_scale[i] = rows[i].residual_scale;
    p.kinds.push_back(rows[i].kind);
    p.blocks.push_back(rows[i].kind == ConstraintKind::equality ? rows[i].block : -1);
  }
  return p;
}

VecX violations(const LcpProblem& problem, const Eigen::Ref<const VecX>& impulse) {
  return problem.free_violation + problem.compliance * impulse;
}

WorstResidual worst_residual(const LcpProblem& problem, const Eigen::Ref<const VecX>& violation,
                             const Eigen::Ref<const VecX>& impulse) {
  WorstResidual worst;
  for (Eigen::Index i = 0; i < problem.size(); ++i) {
    const double r =
        row_residual(problem.kinds[i], violation[i], impulse[i], problem.residual_scale[i]);
    if (std::isnan(r)) return {r, i};
    if (worst.row < 0 || r > worst.residual) worst = {r, i};
  }
  return worst;
}

double violation_roundoff_um(const LcpProblem& problem, const Eigen::Ref<const VecX>& impulse) {
  const Eigen::Index m = problem.size();
  VecX terms = problem.free_violation.cwiseAbs();
  VecX count = VecX::Ones(m);
  const Eigen::SparseMatrix<double>& w = problem.compliance;
  for (Eigen::Index j = 0; j < w.outerSize(); ++j) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(w, j); it; ++it) {
      terms[it.row()] += std::abs(it.value() * impulse[j]);
      count[it.row()] += 1;
    }
  }
  const double eps = std::numeric_limits<double>::epsilon();
  double worst = 0;
  for (Eigen::Index i = 0; i < m; ++i) {
    worst = std::max(worst, eps * (count[i] + 1) * terms[i] * problem.residual_scale[i]);
  }
  return worst;
}

std::vector<Eigen::Index> non_finite_rows(const LcpProblem& problem,
                                          const Eigen::Ref<const VecX>& impulse) {
  const Eigen::Index m = problem.size();
  std::vector<char> bad(static_cast<std::size_t>(m), 0);
  for (Eigen::Index i = 0; i < m; ++i) {
    if (!std::isfinite(problem.free_violation[i]) || !std::isfinite(impulse[i]) ||
        !std::isfinite(problem.residual_scale[i])) {
      bad[i] = 1;
    }
  }
  const Eigen::SparseMatrix<double>& w = problem.compliance;
  for (Eigen::Index j = 0; j < w.outerSize(); ++j) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(w, j); it; ++it) {
      if (!std::isfinite(it.value())) bad[it.row()] = bad[j] = 1;
    }
  }
  std::vector<Eigen::Index> out;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (bad[i]) out.push_back(i);
  }
  return out;
}

}  // namespace filosim
