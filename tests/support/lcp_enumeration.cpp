#include "support/lcp_enumeration.h"

#include <Eigen/QR>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>

namespace filosim {
namespace {

// Solves W_AA x = −q_A in the scaled space; empty when the rows of A are inconsistent.
bool solve_active(const MatX& w, const VecX& q, const std::vector<Eigen::Index>& active,
                  double tolerance, VecX& x) {
  const auto a = static_cast<Eigen::Index>(active.size());
  MatX waa(a, a);
  VecX qa(a), scale(a);
  for (Eigen::Index k = 0; k < a; ++k) {
    qa[k] = q[active[k]];
    const double d = w(active[k], active[k]);
    scale[k] = d > 0 ? 1 / std::sqrt(d) : 1;
    for (Eigen::Index l = 0; l < a; ++l) waa(k, l) = w(active[k], active[l]);
  }
  const MatX scaled = scale.asDiagonal() * waa * scale.asDiagonal();
  Eigen::CompleteOrthogonalDecomposition<MatX> cod(scaled);
  cod.setThreshold(std::max(tolerance, 1e-14));
  x = scale.asDiagonal() * cod.solve(-(scale.asDiagonal() * qa)).eval();
  const VecX residual = waa * x + qa;
  const VecX magnitude = qa.cwiseAbs() + waa.cwiseAbs() * x.cwiseAbs();
  for (Eigen::Index k = 0; k < a; ++k) {
    if (!(std::abs(residual[k]) <= tolerance * magnitude[k] + 1e-300)) return false;
  }
  return true;
}

}  // namespace

ExactLcpSolution solve_lcp_by_enumeration(const LcpProblem& problem, double tolerance) {
  const Eigen::Index m = problem.size();
  const MatX w = MatX(problem.compliance);
  const VecX& q = problem.free_violation;
  std::vector<Eigen::Index> equalities, contacts;
  for (Eigen::Index i = 0; i < m; ++i) {
    (problem.kinds[i] == ConstraintKind::contact ? contacts : equalities).push_back(i);
  }
  if (contacts.size() > 20) {
    throw std::invalid_argument("solve_lcp_by_enumeration: more than 20 contact rows");
  }
  std::vector<std::uint32_t> masks(std::size_t{1} << contacts.size());
  std::iota(masks.begin(), masks.end(), 0u);
  std::stable_sort(masks.begin(), masks.end(), [](std::uint32_t a, std::uint32_t b) {
    return std::popcount(a) < std::popcount(b);
  });

  ExactLcpSolution out;
  for (std::uint32_t mask : masks) {
    std::vector<Eigen::Index> active = equalities;
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      if (mask & (1u << k)) active.push_back(contacts[k]);
    }
    VecX x;
    if (!active.empty() && !solve_active(w, q, active, tolerance, x)) continue;
    VecX lambda = VecX::Zero(m);
    for (std::size_t k = 0; k < active.size(); ++k) lambda[active[k]] = x[k];
    const double largest = m > 0 ? lambda.cwiseAbs().maxCoeff() : 0.0;
    const VecX delta = q + w * lambda;
    const VecX magnitude = q.cwiseAbs() + w.cwiseAbs() * lambda.cwiseAbs();
    bool ok = true;
    for (std::size_t k = 0; k < contacts.size() && ok; ++k) {
      const Eigen::Index i = contacts[k];
      ok = (mask & (1u << k)) ? lambda[i] >= -tolerance * largest
                              : delta[i] >= -tolerance * magnitude[i];
    }
    if (!ok) continue;
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      if (mask & (1u << k)) {
        out.active_contacts.push_back(contacts[k]);
        lambda[contacts[k]] = std::max(lambda[contacts[k]], 0.0);
      }
    }
    out.solvable = true;
    out.impulse = lambda;
    out.violation = q + w * lambda;
    return out;
  }
  return out;
}

}  // namespace filosim
