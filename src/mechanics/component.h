#pragma once
// A mechanical component (a cell body or a filopodium) as the constraint layer sees it
// (docs/architecture.md, "Mechanics"; paper Sect. 2.3, eq. 3–4).
//
// One step of linearised implicit Euler, with K = −∂f_el/∂x the SPD tangent stiffness and
// D = r_M M + r_K K the Rayleigh damping:
//
//     A = M + h D + h² K,     A Δv = h (f_ext + f_el(x_t) − D v_t − h K v_t) + Hᵀ λ
//
// λ is a constraint impulse [pN·s]. The step is split as the paper does: free_motion() solves
// with λ = 0 and moves the component to its free state (v_free = v_t + Δv_free,
// x_free = x_t + h v_free); the constraint layer then computes compliances with solve() and
// applies the correction with apply_impulse(): Δv_c = A⁻¹ Hᵀλ, v = v_free + Δv_c,
// x = x_free + h Δv_c.
//
// The compliance of rows H touching a component is H A⁻¹ Hᵀ (compliance()); the constraint layer
// scales and sums it over components (mechanics/compliance.h).
//
// The generalised velocity space of a component is its free DoFs: 3 per body node that is not
// kinematic (driven cores are eliminated), 6 per beam node (linear velocity then angular
// velocity, both in world axes). Constraint rows (H) are written in that space.
#include <Eigen/SparseCore>

#include <cstddef>
#include <functional>

#include "common/types.h"

namespace filosim {

using SparseRowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;  ///< constraint rows H

enum class StepStatus {
  ok,
  not_positive_definite,  ///< the factorisation of A failed
  not_finite,             ///< NaN or Inf in the system or its solution
};

const char* to_string(StepStatus s);

/// Runs task(i) for every i < count in parallel, the threads taking the indices in increasing
/// order as they become free: a component list starts with the bodies, far heavier than the
/// chains, so they start first and on different threads (a partitioner's halves of the range
/// would hand both bodies to one thread). A task's exception is rethrown after the others end.
void for_each_component(std::size_t count, const std::function<void(std::size_t)>& task);

class Component {
 public:
  virtual ~Component() = default;

  /// Number of free velocity DoFs (columns of this component's block of H).
  virtual Eigen::Index dof_count() const = 0;

  /// Assembles and factorises A at the current state, solves the free motion over the
  /// component's own time step (the h its settings give, which its mass floor and any factor of
  /// a rest system were made for) and moves it to its free state. The factorisation is kept for
  /// solve() and apply_impulse().
  virtual StepStatus free_motion() = 0;

  /// out = A⁻¹ rhs for a dof_count() × k block, with this step's factorisation.
  virtual void solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const = 0;

  /// H A⁻¹ Hᵀ (k × k, symmetric) for rows H (k × dof_count()), with this step's factorisation.
  /// The default solves A X = Hᵀ densely and forms H X; components with a Cholesky factor
  /// A = L Lᵀ override it with one triangular solve Y = L⁻¹ Hᵀ and Yᵀ Y: half the
  /// substitution work, and symmetric by construction.
  virtual MatX compliance(const SparseRowMatrix& rows) const;

  /// The constraint correction's velocity change for a generalised impulse g = Hᵀλ
  /// (dof_count() entries): Δv = A⁻¹ g, through solve(). Nothing moves.
  VecX velocity_change(const Eigen::Ref<const VecX>& generalized_impulse) const;

  /// The constraint correction of a velocity change Δv (velocity_change()): v += Δv,
  /// x += h Δv; rotations are taken from the step's start by the whole step's velocity,
  /// q = exp(h ω) q_t (beam_chain.h says why).
  virtual void apply_velocity_change(const Eigen::Ref<const VecX>& velocity_change) = 0;

  /// apply_velocity_change(velocity_change(g)).
  void apply_impulse(const Eigen::Ref<const VecX>& generalized_impulse);

  /// ½ vᵀ M v with the (floored) mass matrix [pN·µm].
  virtual double kinetic_energy() const = 0;
  /// Elastic energy at the current state [pN·µm].
  virtual double elastic_energy() const = 0;
};

}  // namespace filosim
