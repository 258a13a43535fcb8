#pragma once
// How a cell body relaxes, and the part of the mass floor it can carry without ringing
// (docs/architecture.md, "Overdamped, always").
//
// A body's nodes carry the numerical mass floor against their own local stiffness (tet_mass.h).
// Its slowest mode with the core held (the body swaying about its core) is far softer than
// that: in the paper's two-cell scene it has a damping ratio of 0.34 under the paper's Rayleigh
// damping and rings with a period of about a second. As for filopodia (beam_relaxation.h), the
// floor is lowered by one factor s on every node's floor excess,
//     m(s) = m_physical + s (m_floored − m_physical),
// to the largest s in [0, 1] at which the slowest mode reaches solver.min_damping_ratio. With
// Rayleigh damping alone the ratio of a mode of eigenvalue λ = ω² (M-normalised) is
// ζ = (r_M + r_K λ) / 2√λ, so the target is an eigenvalue λ* and, the floor dominating the
// mass, λ(s) ≈ λ(1) / s: a few fixed-point steps s ← s λ(s) / λ* find it.
#include <optional>

#include "common/types.h"
#include "mechanics/mode_damping.h"
#include "mechanics/sparse_cholesky.h"

namespace filosim {

/// The lowest eigenvalues of K φ = λ M φ for one K (the free DoFs of a body, SPD) and lumped
/// masses that may change between calls: K is factorised once, and each call runs subspace
/// iteration with Rayleigh–Ritz from the previous call's subspace.
class BodyModeSolver {
 public:
  explicit BodyModeSolver(const SparseUpper& stiffness);
  bool ok() const { return ok_; }  ///< K was positive definite
  /// λ₁ for lumped masses per DoF (size of K); nothing if not ok() or Rayleigh–Ritz failed.
  std::optional<double> lowest_eigenvalue(const VecX& dof_masses);

 private:
  Eigen::SparseMatrix<double> stiffness_;  // both triangles
  SparseCholesky factor_;
  MatX subspace_;
  bool ok_ = false;
};

struct BodyFloorScale {
  double scale = 1.0;
  std::optional<ModeDamping> mode;  ///< the slowest mode with m(s)
};

/// The floor scale s of the file comment, per-DoF masses; min_damping_ratio > 0. s = 1 when the
/// whole floor reaches the ratio already, and when no s in [0, 1] does (no r_K: lowering the
/// floor would only spoil the conditioning).
BodyFloorScale body_floor_scale(BodyModeSolver& solver, const VecX& physical, const VecX& floored,
                                double rayleigh_mass_per_s, double rayleigh_stiffness_s,
                                double min_damping_ratio);

}  // namespace filosim
