#include "mechanics/tet_slowest_mode.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace filosim {

BodyModeSolver::BodyModeSolver(const SparseUpper& stiffness)
    : stiffness_(stiffness.selfadjointView<Eigen::Upper>()) {
  if (stiffness.rows() == 0) return;
  factor_.analyze(stiffness);
  ok_ = factor_.factorize(stiffness) == CholeskyStatus::ok;
}

std::optional<double> BodyModeSolver::lowest_eigenvalue(const VecX& dof_masses) {
  if (!ok_) return std::nullopt;
  const Eigen::Index n = stiffness_.rows();
  assert(dof_masses.size() == n);
  // p = 8 columns: the lowest Ritz value converges as (λ₁/λ₉)² per iteration, past the
  // near-degenerate lowest modes of a round body. Deterministic start: smooth fields of the
  // DoF index.
  constexpr int p = 8;
  if (subspace_.cols() != p) {
    subspace_.resize(n, p);
    for (Eigen::Index i = 0; i < n; ++i)
      for (int j = 0; j < p; ++j)
        subspace_(i, j) = std::cos(0.37 * (j + 1) * static_cast<double>(i) + j);
  }
  double lowest = 0.0;
  MatX y(n, p);
  for (int iteration = 0; iteration < 200; ++iteration) {
    factor_.solve(dof_masses.asDiagonal() * subspace_, y);
    const MatX reduced_k = y.transpose() * (stiffness_ * y);
    const MatX reduced_m = y.transpose() * dof_masses.asDiagonal() * y;
    const Eigen::GeneralizedSelfAdjointEigenSolver<MatX> ritz(reduced_k, reduced_m);
    if (ritz.info() != Eigen::Success) return std::nullopt;
    subspace_ = y * ritz.eigenvectors();  // M-orthonormal, ascending Ritz values
    const double previous = lowest;
    lowest = ritz.eigenvalues()[0];
    if (iteration > 0 && std::abs(lowest - previous) <= 1e-10 * lowest) break;
  }
  return lowest;
}

BodyFloorScale body_floor_scale(BodyModeSolver& solver, const VecX& physical, const VecX& floored,
                                double rayleigh_mass_per_s, double rayleigh_stiffness_s,
                                double min_damping_ratio) {
  assert(min_damping_ratio > 0 && physical.size() == floored.size());
  const auto mode_at = [&](double s) -> std::optional<ModeDamping> {
    const std::optional<double> lambda =
        solver.lowest_eigenvalue(physical + s * (floored - physical));
    if (!lambda) return std::nullopt;
    return rayleigh_mode(*lambda, rayleigh_mass_per_s, rayleigh_stiffness_s);
  };
  BodyFloorScale whole{1.0, mode_at(1.0)};
  if (!whole.mode || whole.mode->damping_ratio() >= min_damping_ratio ||
      rayleigh_stiffness_s <= 0) {
    return whole;
  }
  // ζ(λ) = min_damping_ratio at the larger root of r_K λ − 2ζ√λ + r_M = 0 (ζ grows with λ
  // there): √λ* = (ζ + √(ζ² − r_K r_M)) / r_K. Below ζ = √(r_K r_M) every λ reaches it.
  const double zeta = min_damping_ratio;
  const double radicand = zeta * zeta - rayleigh_stiffness_s * rayleigh_mass_per_s;
  if (radicand <= 0) return whole;
  const double root = (zeta + std::sqrt(radicand)) / rayleigh_stiffness_s;
  const double target = root * root;
  double s = 1.0;
  std::optional<ModeDamping> mode = whole.mode;
  for (int step = 0; step < 20; ++step) {
    // Aim 0.1 % past the target so that the last step lands on the reaching side.
    s = std::clamp(s * mode->stiffness / (1.001 * target), 0.0, 1.0);
    mode = mode_at(s);
    if (!mode) return whole;
    if (mode->damping_ratio() >= zeta && mode->stiffness <= 1.01 * target) break;
    if (s == 0.0) break;
  }
  if (mode->damping_ratio() < zeta) return whole;  // not even the physical masses reach it
  return {s, mode};
}

}  // namespace filosim
