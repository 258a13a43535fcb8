#include "linear_test_component.h"

#include <stdexcept>

namespace filosim::test {

LinearTestComponent::LinearTestComponent(VecX mass, MatX stiffness, double rayleigh_mass,
                                         double rayleigh_stiffness, double time_step_s)
    : mass_(std::move(mass)),
      stiffness_(std::move(stiffness)),
      rayleigh_mass_(rayleigh_mass),
      rayleigh_stiffness_(rayleigh_stiffness),
      h_(time_step_s),
      external_force_(VecX::Zero(mass_.size())),
      x_(VecX::Zero(mass_.size())),
      v_(VecX::Zero(mass_.size())),
      // Eigen's LLT leaves its status uninitialised until compute(), and copying it then reads
      // that (UBSan): start from a valid factorisation.
      factor_(MatX::Identity(mass_.size(), mass_.size())) {}

StepStatus LinearTestComponent::free_motion() {
  const double h = h_;
  const MatX m = mass_.asDiagonal();
  const MatX d = rayleigh_mass_ * m + rayleigh_stiffness_ * stiffness_;
  a_ = m + h * d + h * h * stiffness_;
  factor_.compute(a_);
  if (factor_.info() != Eigen::Success) return StepStatus::not_positive_definite;
  const VecX b = h * (external_force_ - stiffness_ * x_ - d * v_ - h * (stiffness_ * v_));
  const VecX dv = factor_.solve(b);
  if (!dv.allFinite()) return StepStatus::not_finite;
  v_ += dv;
  x_ += h * v_;
  return StepStatus::ok;
}

void LinearTestComponent::solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const {
  ++solve_calls_;
  out = factor_.solve(rhs);
}

void LinearTestComponent::apply_velocity_change(const Eigen::Ref<const VecX>& velocity_change) {
  if (velocity_change.size() != dof_count()) {
    throw std::invalid_argument("LinearTestComponent::apply_velocity_change: wrong size");
  }
  v_ += velocity_change;
  x_ += h_ * velocity_change;
}

double LinearTestComponent::kinetic_energy() const { return 0.5 * v_.dot(mass_.asDiagonal() * v_); }

double LinearTestComponent::elastic_energy() const { return 0.5 * x_.dot(stiffness_ * x_); }

LinearTestComponent random_component(RandomStream& random, Eigen::Index n, double stiffness) {
  VecX mass(n);
  MatX b(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    mass[i] = random.uniform(0.5, 2.0);
    for (Eigen::Index j = 0; j < n; ++j) b(i, j) = random.normal();
  }
  return LinearTestComponent(mass, stiffness * b * b.transpose());
}

}  // namespace filosim::test
