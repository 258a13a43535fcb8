#pragma once
// One corotational Timoshenko beam element as pure functions: energy, its
// exact gradient, the consistent tangent, and the symmetric approximation the chain assembles.
//
// Energy E = ½ dᵀ K̄ d with d = (ū, θ̄_a, θ̄_b) the corotational deformation (beam_kinematics.h:
// Crisfield's frame from the chord and the mean nodal triad) and K̄ the local Timoshenko
// stiffness with shear (beam_section.h). DoFs δ = (δx_a, δθ_a, δx_b, δθ_b): positions [µm] and
// spatial rotation perturbations q → exp(δθ) q [rad], the same space as a beam node's
// velocity (linear, angular in world axes).
//
// Gradient ∇E = Bᵀ K̄ d (B = ∂d/∂δ, closed form), so f_el = −∇E: forces [pN], moments [pN·µm].
// Consistent tangent K_c = ∂(∇E)/∂δ = Bᵀ K̄ B + Σ_k (K̄ d)_k ∂B_kᵀ/∂δ: not symmetric (rotations
// do not commute), and indefinite under compression. The chain assembles the Gauss–Newton part
// K_GN = Bᵀ K̄ B instead: symmetric positive semidefinite for every configuration, so
// A = M + hD + h²K stays SPD (the block Cholesky never meets an indefinite pivot, even when a
// filopodium is pushed beyond buckling), equal to K_c wherever the local stresses K̄ d vanish
// (at rest and under any rigid motion), and it needs no derivative of B. What it drops is the
// geometric stiffness of a stressed element: that changes the linearised step, not the
// equilibria it converges to.
#include "common/types.h"
#include "mechanics/beam_section.h"

namespace filosim {

using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat7x12 = Eigen::Matrix<double, 7, 12>;

/// The two end nodes of an element: positions [µm] and rotations (node axes → world).
struct BeamElementState {
  Vec3 xa = Vec3::Zero();
  Quat qa = Quat::Identity();
  Vec3 xb = Vec3::Zero();
  Quat qb = Quat::Identity();
};

/// What an element keeps from its rest configuration.
struct BeamElementRest {
  double length_um = 0.0;            ///< rest chord length L, > 0
  Quat offset_a = Quat::Identity();  ///< node a axes → element rest frame: t_a = q_a ⊗ o_a
  Quat offset_b = Quat::Identity();  ///< likewise for node b
  Mat7 stiffness = Mat7::Zero();     ///< K̄ on d = (ū, θ̄_a, θ̄_b), SPD
};

/// Rest data of an element whose rest configuration is `rest`: its chord must not be turned
/// by 90° or more from the mean of the two rest node frames' x axes.
BeamElementRest make_beam_element_rest(const BeamSection& section, const BeamElementState& rest);

struct BeamKinematics {
  Vec7 deformation;  ///< d = (ū [µm], θ̄_a [rad], θ̄_b [rad]), element axes
  Mat7x12 jacobian;  ///< B = ∂d/∂δ
};
BeamKinematics beam_kinematics(const BeamElementRest& rest, const BeamElementState& state);

/// E [pN·µm].
double beam_energy(const BeamElementRest& rest, const BeamElementState& state);
/// ∇E = −f_el (12: forces on a, moments on a, forces on b, moments on b, world axes).
Vec12 beam_energy_gradient(const BeamElementRest& rest, const BeamElementState& state);
/// K_GN = Bᵀ K̄ B, 12×12 symmetric positive semidefinite: the assembled tangent.
Mat12 beam_gauss_newton_stiffness(const BeamElementRest& rest, const BeamElementState& state);
/// K_c = ∂(∇E)/∂δ, 12×12, not symmetric (exact: automatic differentiation of the closed-form
/// gradient; for tests and Newton solves, about 20× the cost of beam_evaluate()).
Mat12 beam_consistent_stiffness(const BeamElementRest& rest, const BeamElementState& state);

/// Energy, gradient and K_GN from one evaluation of the kinematics (the chain's hot path).
struct BeamElementEvaluation {
  double energy = 0.0;
  Vec12 gradient = Vec12::Zero();
  Mat12 stiffness = Mat12::Zero();  ///< K_GN
};
BeamElementEvaluation beam_evaluate(const BeamElementRest& rest, const BeamElementState& state);

}  // namespace filosim
