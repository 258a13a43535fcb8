#include "mechanics/lcp_certificate.h"

#include <cmath>

namespace filosim {
namespace {

bool has_contact_part(const LcpProblem& p, const VecX& d) {
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (p.kinds[i] == ConstraintKind::contact && d[i] != 0) return true;
  }
  return false;
}

// ρ = max_i |r_i| / (|W| |d|)_i over the rows that d reaches; 0 when it reaches none.
double cancellation(const LcpProblem& p, const VecX& d, const VecX& r) {
  VecX terms = VecX::Zero(p.size());
  const Eigen::SparseMatrix<double>& w = p.compliance;
  for (Eigen::Index j = 0; j < w.outerSize(); ++j) {
    if (d[j] == 0) continue;
    for (Eigen::SparseMatrix<double>::InnerIterator it(w, j); it; ++it) {
      terms[it.row()] += std::abs(it.value() * d[j]);
    }
  }
  double worst = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (terms[i] > 0) worst = std::max(worst, std::abs(r[i]) / terms[i]);
  }
  return worst;
}

}  // namespace

InfeasibilityCertificate evaluate_certificate(const LcpProblem& problem,
                                              const Eigen::Ref<const VecX>& direction,
                                              const CertificateSettings& settings) {
  InfeasibilityCertificate cert;
  VecX d = direction;
  for (Eigen::Index i = 0; i < problem.size(); ++i) {
    if (problem.kinds[i] == ConstraintKind::contact) d[i] = std::max(d[i], 0.0);
  }
  if (problem.free_violation.dot(d) > 0 && !has_contact_part(problem, d)) d = -d;
  cert.direction = d;
  const double q_d = problem.free_violation.dot(d);
  const double scaled_l1 = (d.array().abs() / problem.residual_scale.array()).sum();
  if (!(q_d < 0) || !(scaled_l1 > 0)) return cert;

  const VecX r = problem.compliance * d;
  cert.cancellation = cancellation(problem, d, r);
  cert.unavoidable_residual_um = -q_d / scaled_l1;
  const double demand = -q_d - settings.threshold_um * scaled_l1;
  const double r_l1 = (r.array().abs() * problem.residual_scale.array()).sum();
  cert.impulse_lower_bound = r_l1 > 0 ? demand / r_l1 : std::numeric_limits<double>::infinity();

  const double largest = (d.array().abs() / problem.residual_scale.array()).maxCoeff();
  for (Eigen::Index i = 0; i < problem.size(); ++i) {
    if (std::abs(d[i]) / problem.residual_scale[i] >= 1e-3 * largest) cert.rows.push_back(i);
  }
  cert.proves_infeasible = demand > 0 && (cert.cancellation <= settings.null_tolerance ||
                                          cert.impulse_lower_bound > settings.impulse_limit);
  return cert;
}

}  // namespace filosim
