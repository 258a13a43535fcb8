#include "mechanics/beam_relaxation.h"

#include <cassert>
#include <cmath>

namespace filosim {
namespace {

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// x ← B x for per-node 6×6 blocks of nodes 1..n−1 (the clamped chain), x 6×(n−1).
Matrix6X block_times(const std::vector<Mat6>& blocks, const Matrix6X& x) {
  Matrix6X out(6, x.cols());
  for (Eigen::Index j = 0; j < x.cols(); ++j) out.col(j) = blocks[j + 1] * x.col(j);
  return out;
}

double dot(const Matrix6X& a, const Matrix6X& b) { return a.cwiseProduct(b).sum(); }

}  // namespace

std::optional<ModeDamping> slowest_clamped_mode(const ChainDynamics& chain) {
  const Eigen::Index n = chain.stiffness.block_count();
  assert(n >= 2 && static_cast<Eigen::Index>(chain.mass.size()) == n &&
         static_cast<Eigen::Index>(chain.drag.size()) == n);
  BlockTridiagonal clamped(n - 1);
  for (Eigen::Index j = 0; j + 1 < n; ++j) {
    clamped.diagonal(j) = chain.stiffness.diagonal(j + 1);
    if (j + 2 < n) clamped.lower(j) = chain.stiffness.lower(j + 1);
  }
  BlockTridiagonalCholesky factor;
  if (factor.factorize(clamped) != StepStatus::ok) return std::nullopt;
  // Start from a shape that grows towards the tip in every DoF: it is not M-orthogonal to the
  // bending mode. The Rayleigh quotient converges as (ω₁/ω₂)⁴ per iteration.
  Matrix6X x(6, n - 1);
  for (Eigen::Index j = 0; j + 1 < n; ++j) {
    const double s = static_cast<double>(j + 1) / static_cast<double>(n - 1);
    x.col(j).setConstant(s * s);
  }
  double eigenvalue = 0.0;
  for (int iteration = 0; iteration < 1000; ++iteration) {
    Matrix6X y = block_times(chain.mass, x);
    Eigen::Map<VecX> flat(y.data(), y.size());
    factor.solve_in_place(flat);
    x = y / std::sqrt(dot(y, block_times(chain.mass, y)));
    const MatX kx = clamped.multiply(Eigen::Map<const VecX>(x.data(), x.size()));
    const double previous = eigenvalue;
    eigenvalue = Eigen::Map<const VecX>(x.data(), x.size()).dot(kx.col(0));
    if (std::abs(eigenvalue - previous) <= 1e-12 * eigenvalue) break;
  }
  return rayleigh_mode(eigenvalue, chain.rayleigh_mass_per_s, chain.rayleigh_stiffness_s,
                       dot(x, block_times(chain.drag, x)));
}

FloorScale overdamping_floor_scale(ChainDynamics chain, const std::vector<Mat6>& physical,
                                   const std::vector<Mat6>& floored, double min_damping_ratio) {
  assert(min_damping_ratio > 0 && physical.size() == floored.size());
  chain.mass.resize(physical.size());
  const auto set_scale = [&](double s) {
    for (std::size_t i = 0; i < physical.size(); ++i)
      chain.mass[i] = physical[i] + s * (floored[i] - physical[i]);
  };
  const auto mode_at = [&](double s) {
    set_scale(s);
    return slowest_clamped_mode(chain);
  };
  FloorScale whole{1.0, mode_at(1.0)};
  if (!whole.mode || whole.mode->damping_ratio() >= min_damping_ratio) return whole;
  const std::optional<ModeDamping> bare = mode_at(0.0);
  if (!bare || bare->damping_ratio() < min_damping_ratio) return whole;
  // Bisection between a scale that reaches the ratio and one that does not. Where r_K and the
  // drag dominate, the ratio falls as the floor grows (r_K ω and the drag per unit modal mass
  // both fall), so this is the largest such s; 0.1 % of s in log₂(1/s) + 10 factorisations.
  double low = 0.0, high = 1.0;
  std::optional<ModeDamping> at_low = bare;
  while (high - low > 1e-3 * high) {
    const double mid = 0.5 * (low + high);
    const std::optional<ModeDamping> m = mode_at(mid);
    if (m && m->damping_ratio() >= min_damping_ratio) {
      low = mid;
      at_low = m;
    } else {
      high = mid;
    }
  }
  return {low, at_low};
}

}  // namespace filosim
