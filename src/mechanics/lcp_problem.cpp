#include "mechanics/lcp_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace filosim {

LcpProblem make_lcp_problem(std::span<const ConstraintRow> rows,
                            Eigen::SparseMatrix<double> compliance) {
  const auto m = static_cast<Eigen::Index>(rows.size());
  if (compliance.rows() != m || compliance.cols() != m) {
    throw std::invalid_argument("make_lcp_problem: W is not rows × rows");
  }
  LcpProblem p;
  p.compliance.swap(compliance);  // no move assignment in Eigen 3.4's SparseMatrix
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

namespace {

// add(i, W_ij λ_j) for each stored entry of the columns whose λ_j is not zero, column by
// column.
template <class Add>
void for_each_term(const Eigen::SparseMatrix<double>& w, const Eigen::Ref<const VecX>& impulse,
                   Add&& add) {
  for (Eigen::Index j = 0; j < w.outerSize(); ++j) {
    const double lambda = impulse[j];
    if (lambda == 0.0) continue;
    for (Eigen::SparseMatrix<double>::InnerIterator it(w, j); it; ++it) {
      add(it.row(), it.value() * lambda);
    }
  }
}

// δ = q + Wλ, and (when `terms` is given) Σ_j |W_ij λ_j| per row, in one pass over the columns
// of W whose λ_j is not zero: a column with λ_j = 0 adds exact zeros, so skipping it changes no
// bit, and in the subspace steps' trial points most contacts are released. A row's two sums
// sit side by side, so that each entry of W updates one pair in one cache line (two arrays
// were two scattered read-modify-writes per entry; this pass is most of the subspace steps).
void product_pass(const LcpProblem& problem, const Eigen::Ref<const VecX>& impulse, VecX& violation,
                  VecX* terms) {
  const Eigen::SparseMatrix<double>& w = problem.compliance;
  if (terms == nullptr) {  // Wλ first, then q: the sum as Eigen forms it
    violation = problem.free_violation + compliance_times(problem, impulse);
    return;
  }
  Eigen::Matrix2Xd sums(2, problem.size());  // per row: Σ W_ij λ_j, |q_i| + Σ |W_ij λ_j|
  sums.row(0).setZero();
  sums.row(1) = problem.free_violation.cwiseAbs().transpose();
  for_each_term(w, impulse, [&](Eigen::Index row, double term) {
    sums.col(row) += Eigen::Vector2d(term, std::abs(term));
  });
  violation = problem.free_violation + sums.row(0).transpose();
  *terms = sums.row(1).transpose();
}

// The rounding bound of violation_roundoff_um() from the summed magnitudes: row i of W has as
// many entries as column i (both triangles stored).
double roundoff_from_terms(const LcpProblem& problem, const VecX& terms) {
  const Eigen::SparseMatrix<double>& w = problem.compliance;
  const double eps = std::numeric_limits<double>::epsilon();
  double worst = 0;
  for (Eigen::Index i = 0; i < problem.size(); ++i) {
    const double count = 1.0 + static_cast<double>(w.outerIndexPtr()[i + 1] - w.outerIndexPtr()[i]);
    worst = std::max(worst, eps * (count + 1) * terms[i] * problem.residual_scale[i]);
  }
  return worst;
}

}  // namespace

VecX compliance_times(const LcpProblem& problem, const Eigen::Ref<const VecX>& v) {
  VecX out = VecX::Zero(problem.size());
  for_each_term(problem.compliance, v, [&](Eigen::Index row, double term) { out[row] += term; });
  return out;
}

VecX violations(const LcpProblem& problem, const Eigen::Ref<const VecX>& impulse) {
  VecX violation;
  product_pass(problem, impulse, violation, nullptr);
  return violation;
}

double violations_with_roundoff(const LcpProblem& problem, const Eigen::Ref<const VecX>& impulse,
                                VecX& violation) {
  VecX terms;
  product_pass(problem, impulse, violation, &terms);
  return roundoff_from_terms(problem, terms);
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
  VecX violation;
  return violations_with_roundoff(problem, impulse, violation);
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
  // W's entries are looked at one by one only when one of them is not finite (or W is not
  // compressed): that pass was a quarter of a solve's set-up.
  if (!w.isCompressed() || !Eigen::Map<const VecX>(w.valuePtr(), w.nonZeros()).allFinite()) {
    for (Eigen::Index j = 0; j < w.outerSize(); ++j) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(w, j); it; ++it) {
        if (!std::isfinite(it.value())) bad[it.row()] = bad[j] = 1;
      }
    }
  }
  std::vector<Eigen::Index> out;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (bad[i]) out.push_back(i);
  }
  return out;
}

}  // namespace filosim
