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

// ν = ‖D W d‖₂ / ‖D⁻¹ d‖₂ over the rows with W_ii > 0; rows without compliance are exactly
// rigid and do not enter the scale.
double null_measure(const LcpProblem& p, const VecX& d, const VecX& r) {
  const VecX diag = p.compliance.diagonal();
  double num = 0, den = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (diag[i] > 0) {
      num += r[i] * r[i] / diag[i];
      den += d[i] * d[i] * diag[i];
    } else if (r[i] != 0) {
      return std::numeric_limits<double>::infinity();
    }
  }
  if (num == 0) return 0;
  return den > 0 ? std::sqrt(num / den) : std::numeric_limits<double>::infinity();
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
  cert.null_measure = null_measure(problem, d, r);
  cert.unavoidable_residual_um = -q_d / scaled_l1;
  const double demand = -q_d - settings.threshold_um * scaled_l1;
  const double r_l1 = (r.array().abs() * problem.residual_scale.array()).sum();
  cert.impulse_lower_bound = r_l1 > 0 ? demand / r_l1 : std::numeric_limits<double>::infinity();

  const double largest = (d.array().abs() / problem.residual_scale.array()).maxCoeff();
  for (Eigen::Index i = 0; i < problem.size(); ++i) {
    if (std::abs(d[i]) / problem.residual_scale[i] >= 1e-3 * largest) cert.rows.push_back(i);
  }
  cert.proves_infeasible = demand > 0 && (cert.null_measure <= settings.singular_tolerance ||
                                          cert.impulse_lower_bound > settings.impulse_limit);
  return cert;
}

}  // namespace filosim
