#include "mechanics/beam_chain.h"

#include <algorithm>
#include <cassert>

#include "mechanics/rotation.h"

namespace filosim {

BeamChain::BeamChain(const Mat3X& rest_positions, const std::vector<Quat>& rest_rotations,
                     double radius_um, const Material& material, double time_step_s,
                     double min_mass_ratio)
    : section_(circular_beam_section(radius_um, material.young_pa, material.poisson)),
      material_(material),
      positions_(rest_positions),
      rotations_(rest_rotations),
      velocities_(Matrix6X::Zero(6, rest_positions.cols())),
      loads_(Matrix6X::Zero(6, rest_positions.cols())) {
  const Eigen::Index n = rest_positions.cols();
  assert(n >= 2 && static_cast<Eigen::Index>(rest_rotations.size()) == n);
  assert(time_step_s > 0 && min_mass_ratio >= 0);
  for (Quat& q : rotations_) q.normalize();
  for (Eigen::Index e = 0; e + 1 < n; ++e)
    elements_.push_back(make_beam_element_rest(section_, element_state(e)));
  BlockTridiagonal rest_stiffness(n);
  assemble(&rest_stiffness, nullptr);
  std::vector<Mat6> diagonal(n);
  for (Eigen::Index i = 0; i < n; ++i) diagonal[i] = rest_stiffness.diagonal(i);
  masses_ = beam_lumped_masses(rest_positions, rotations_, radius_um, material.density_mg_per_um3,
                               diagonal, min_mass_ratio * time_step_s * time_step_s);
  system_.resize(n);
}

BeamChain::BeamChain(const FilopodiumGeometry& geometry, const Material& material,
                     double time_step_s, double min_mass_ratio)
    : BeamChain(geometry.rest_positions, geometry.rest_rotations, geometry.radius_um, material,
                time_step_s, min_mass_ratio) {}

BeamElementState BeamChain::element_state(Eigen::Index e) const {
  return {positions_.col(e), rotations_[e], positions_.col(e + 1), rotations_[e + 1]};
}

double BeamChain::assemble(BlockTridiagonal* stiffness, Matrix6X* forces) const {
  if (stiffness) stiffness->set_zero();
  if (forces) *forces = Matrix6X::Zero(6, node_count());
  double energy = 0.0;
  for (Eigen::Index e = 0; e + 1 < node_count(); ++e) {
    const BeamElementEvaluation ev = beam_evaluate(elements_[e], element_state(e));
    energy += ev.energy;
    if (forces) {
      forces->col(e) -= ev.gradient.head<6>();
      forces->col(e + 1) -= ev.gradient.tail<6>();
    }
    if (stiffness) {
      stiffness->diagonal(e) += ev.stiffness.topLeftCorner<6, 6>();
      stiffness->diagonal(e + 1) += ev.stiffness.bottomRightCorner<6, 6>();
      stiffness->lower(e) += ev.stiffness.bottomLeftCorner<6, 6>();
    }
  }
  return energy;
}

Mat6 BeamChain::mass_block(Eigen::Index i) const {
  const Mat3 r = rotations_[i].toRotationMatrix();
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = masses_[i].mass_mg * Mat3::Identity();
  m.bottomRightCorner<3, 3>() = r * masses_[i].inertia_local * r.transpose();
  return m;
}

StepStatus BeamChain::free_motion(double h) {
  assert(h > 0);
  const Eigen::Index n = node_count();
  BlockTridiagonal stiffness(n);
  Matrix6X forces;
  assemble(&stiffness, &forces);
  const double rm = material_.rayleigh_mass_per_s, rk = material_.rayleigh_stiffness_s;
  // b = h (f_ext + f_el − r_M M v − (r_K + h) K v), A = (1 + h r_M) M + (h r_K + h²) K.
  const Eigen::Map<const VecX> v(velocities_.data(), 6 * n);
  Matrix6X b = loads_ + forces;
  Eigen::Map<VecX>(b.data(), 6 * n) -= (rk + h) * stiffness.multiply(v);
  const double stiffness_factor = h * rk + h * h;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Mat6 m = mass_block(i);
    b.col(i) -= rm * m * velocities_.col(i);
    system_.diagonal(i) = (1.0 + h * rm) * m + stiffness_factor * stiffness.diagonal(i);
    if (i + 1 < n) system_.lower(i) = stiffness_factor * stiffness.lower(i);
  }
  b *= h;
  const StepStatus status = factor_.factorize(system_);
  if (status != StepStatus::ok) return status;
  Eigen::Map<VecX> rhs(b.data(), 6 * n);
  factor_.solve_in_place(rhs);
  if (!b.allFinite()) return StepStatus::not_finite;
  step_ = h;
  velocities_ += b;
  advance(h, velocities_);
  return StepStatus::ok;
}

void BeamChain::solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const {
  out = rhs;
  factor_.solve_in_place(out);
}

void BeamChain::apply_impulse(const Eigen::Ref<const VecX>& generalized_impulse) {
  assert(generalized_impulse.size() == dof_count());
  Matrix6X dv = Eigen::Map<const Matrix6X>(generalized_impulse.data(), 6, node_count());
  Eigen::Map<VecX> flat(dv.data(), dof_count());
  factor_.solve_in_place(flat);
  velocities_ += dv;
  advance(step_, dv);
}

MatX BeamChain::compliance(const SparseRowMatrix& rows) const { return factor_.compliance(rows); }

void BeamChain::advance(double h, const Matrix6X& velocity) {
  positions_ += h * velocity.topRows<3>();
  for (Eigen::Index i = 0; i < node_count(); ++i)
    rotations_[i] = rotate_spatially(rotations_[i], h * velocity.col(i).tail<3>());
}

double BeamChain::kinetic_energy() const {
  double energy = 0.0;
  for (Eigen::Index i = 0; i < node_count(); ++i)
    energy += 0.5 * velocities_.col(i).dot(mass_block(i) * velocities_.col(i));
  return energy;
}

double BeamChain::elastic_energy() const { return assemble(nullptr, nullptr); }

Matrix6X BeamChain::elastic_forces() const {
  Matrix6X forces;
  assemble(nullptr, &forces);
  return forces;
}

void BeamChain::set_state(const Mat3X& positions, const std::vector<Quat>& rotations,
                          const Matrix6X& velocities) {
  assert(positions.cols() == node_count() && velocities.cols() == node_count() &&
         static_cast<Eigen::Index>(rotations.size()) == node_count());
  positions_ = positions;
  rotations_ = rotations;
  for (Quat& q : rotations_) q.normalize();
  velocities_ = velocities;
}

void BeamChain::set_tip_force(const Vec3& force_pn) {
  loads_.col(node_count() - 1).head<3>() = force_pn;
}

void BeamChain::set_external_load(Eigen::Index node, const Vec6& force_and_moment) {
  loads_.col(node) = force_and_moment;
}

Eigen::Index BeamChain::floored_node_count() const {
  return std::count_if(masses_.begin(), masses_.end(),
                       [](const BeamNodeMass& m) { return m.floored; });
}

}  // namespace filosim
