#pragma once
// A linear mechanical component for the constraint-layer tests (the real ones, tet bodies and
// beam chains, live on their own): DoFs are displacements x from rest with a diagonal mass M and
// a symmetric positive semidefinite stiffness K, Rayleigh damping D = r_M M + r_K K, and the
// step of component.h: A = M + h D + h² K,  A Δv = h (f_ext − K x − D v − h K v).
// Being linear, a row's value after any correction is exactly δ_free + H (x − x_free), which
// lets the tests check the correction against the component's own motion.
#include <Eigen/Cholesky>

#include "common/random.h"
#include "mechanics/component.h"

namespace filosim::test {

class LinearTestComponent : public Component {
 public:
  /// mass: n entries [mg], > 0; stiffness: n × n symmetric PSD [pN/µm]; h: its time step [s].
  LinearTestComponent(VecX mass, MatX stiffness, double rayleigh_mass = 0.1,
                      double rayleigh_stiffness = 0.1, double time_step_s = 0.01);

  void set_external_force(VecX force) { external_force_ = std::move(force); }

  Eigen::Index dof_count() const override { return mass_.size(); }
  StepStatus free_motion() override;
  void solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const override;
  void apply_velocity_change(const Eigen::Ref<const VecX>& velocity_change) override;
  double kinetic_energy() const override;
  double elastic_energy() const override;

  const VecX& displacement() const { return x_; }
  const VecX& velocity() const { return v_; }
  /// A of the last free_motion() (n × n, SPD).
  const MatX& system_matrix() const { return a_; }
  int solve_calls() const { return solve_calls_; }

 private:
  VecX mass_;
  MatX stiffness_;
  double rayleigh_mass_, rayleigh_stiffness_;
  double h_;  // its time step [s]
  VecX external_force_;
  VecX x_, v_;
  MatX a_;
  Eigen::LLT<MatX> factor_;
  mutable int solve_calls_ = 0;
};

/// A component with n DoFs, masses in [0.5, 2] mg and K = B Bᵀ (B: n × n, entries N(0, 1))
/// scaled by `stiffness` [pN/µm].
LinearTestComponent random_component(RandomStream& random, Eigen::Index n, double stiffness);

}  // namespace filosim::test
