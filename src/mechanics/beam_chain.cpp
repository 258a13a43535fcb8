#include "mechanics/beam_chain.h"

#include <algorithm>
#include <cassert>

#include "mechanics/beam_relaxation.h"
#include "mechanics/rotation.h"

namespace filosim {

namespace {

double chain_length(const Mat3X& x) {
  double length = 0.0;
  for (Eigen::Index e = 0; e + 1 < x.cols(); ++e) length += (x.col(e + 1) - x.col(e)).norm();
  return length;
}

// The 6×6 mass block of a node with rotation r (node axes → world).
Mat6 node_mass_block(const BeamNodeMass& m, const Mat3& r) {
  Mat6 block = Mat6::Zero();
  block.topLeftCorner<3, 3>() = m.mass_mg * Mat3::Identity();
  block.bottomRightCorner<3, 3>() = r * m.inertia_local * r.transpose();
  return block;
}

std::vector<Mat6> mass_blocks(const std::vector<BeamNodeMass>& masses,
                              const std::vector<Quat>& rotations) {
  std::vector<Mat6> blocks;
  for (std::size_t i = 0; i < masses.size(); ++i)
    blocks.push_back(node_mass_block(masses[i], rotations[i].toRotationMatrix()));
  return blocks;
}

}  // namespace

BeamChain::BeamChain(const Mat3X& rest_positions, const std::vector<Quat>& rest_rotations,
                     double radius_um, const Material& material, const BeamChainSettings& settings)
    : section_(circular_beam_section(radius_um, material.young_pa, material.poisson)),
      material_(material),
      drag_(slender_rod_drag(settings.medium_viscosity_pa_s, chain_length(rest_positions),
                             radius_um)),
      positions_(rest_positions),
      rotations_(rest_rotations),
      velocities_(Matrix6X::Zero(6, rest_positions.cols())),
      loads_(Matrix6X::Zero(6, rest_positions.cols())),
      time_step_s_(settings.time_step_s) {
  const Eigen::Index n = rest_positions.cols();
  assert(n >= 2 && static_cast<Eigen::Index>(rest_rotations.size()) == n);
  assert(settings.time_step_s > 0 && settings.min_mass_ratio >= 0 &&
         settings.min_damping_ratio >= 0);
  for (Quat& q : rotations_) q.normalize();
  mark_step_start();
  for (Eigen::Index e = 0; e + 1 < n; ++e)
    elements_.push_back(make_beam_element_rest(section_, element_state(e)));
  ChainDynamics rest;
  rest.stiffness.resize(n);
  assemble(&rest.stiffness, nullptr);
  rest.drag = beam_drag_blocks(rest_positions, drag_);
  rest.rayleigh_mass_per_s = material.rayleigh_mass_per_s;
  rest.rayleigh_stiffness_s = material.rayleigh_stiffness_s;
  std::vector<Mat6> diagonal(n);
  for (Eigen::Index i = 0; i < n; ++i) diagonal[i] = rest.stiffness.diagonal(i);
  const double h = settings.time_step_s;
  const std::vector<BeamNodeMass> physical = beam_lumped_masses(
      rest_positions, rotations_, radius_um, material.density_mg_per_um3, diagonal, 0.0);
  masses_ = beam_lumped_masses(rest_positions, rotations_, radius_um, material.density_mg_per_um3,
                               diagonal, settings.min_mass_ratio * h * h);
  if (settings.min_damping_ratio > 0) {
    const FloorScale scale =
        overdamping_floor_scale(rest, mass_blocks(physical, rotations_),
                                mass_blocks(masses_, rotations_), settings.min_damping_ratio);
    floor_scale_ = scale.scale;
    slowest_mode_ = scale.mode;
    for (std::size_t i = 0; i < masses_.size(); ++i) {
      BeamNodeMass& m = masses_[i];
      m.mass_mg = physical[i].mass_mg + floor_scale_ * (m.mass_mg - physical[i].mass_mg);
      m.inertia_local =
          physical[i].inertia_local + floor_scale_ * (m.inertia_local - physical[i].inertia_local);
      m.floored = m.floored && floor_scale_ > 0;
    }
  } else {
    rest.mass = mass_blocks(masses_, rotations_);
    slowest_mode_ = slowest_clamped_mode(rest);
  }
  system_.resize(n);
}

BeamChain::BeamChain(const FilopodiumGeometry& geometry, const Material& material,
                     const BeamChainSettings& settings)
    : BeamChain(geometry.rest_positions, geometry.rest_rotations, geometry.radius_um, material,
                settings) {}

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
  return node_mass_block(masses_[i], rotations_[i].toRotationMatrix());
}

StepStatus BeamChain::free_motion() {
  const double h = time_step_s_;
  const Eigen::Index n = node_count();
  BlockTridiagonal stiffness(n);
  Matrix6X forces;
  assemble(&stiffness, &forces);
  const double rm = material_.rayleigh_mass_per_s, rk = material_.rayleigh_stiffness_s;
  // b = h (f_ext + f_el − r_M M v − Ξ v − (r_K + h) K v),
  // A = (1 + h r_M) M + h Ξ + (h r_K + h²) K.
  const Eigen::Map<const VecX> v(velocities_.data(), 6 * n);
  Matrix6X b = loads_ + forces;
  Eigen::Map<VecX>(b.data(), 6 * n) -= (rk + h) * stiffness.multiply(v);
  const double stiffness_factor = h * rk + h * h;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Mat6 m = mass_block(i);
    const Mat6 drag = beam_drag_block(positions_, i, drag_);
    b.col(i) -= (rm * m + drag) * velocities_.col(i);
    system_.diagonal(i) = (1.0 + h * rm) * m + h * drag + stiffness_factor * stiffness.diagonal(i);
    if (i + 1 < n) system_.lower(i) = stiffness_factor * stiffness.lower(i);
  }
  b *= h;
  const StepStatus status = factor_.factorize(system_);
  if (status != StepStatus::ok) return status;
  Eigen::Map<VecX> rhs(b.data(), 6 * n);
  factor_.solve_in_place(rhs);
  if (!b.allFinite()) return StepStatus::not_finite;
  velocities_ += b;
  mark_step_start();
  advance_from_step_start();
  return StepStatus::ok;
}

void BeamChain::solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const {
  out = rhs;
  factor_.solve_in_place(out);
}

void BeamChain::apply_velocity_change(const Eigen::Ref<const VecX>& velocity_change) {
  assert(velocity_change.size() == dof_count());
  velocities_ += Eigen::Map<const Matrix6X>(velocity_change.data(), 6, node_count());
  advance_from_step_start();
}

MatX BeamChain::compliance(const SparseRowMatrix& rows) const { return factor_.compliance(rows); }

void BeamChain::mark_step_start() {
  step_start_positions_ = positions_;
  step_start_rotations_ = rotations_;
}

void BeamChain::advance_from_step_start() {
  // The correction's velocity is added to the free one and the whole step's rotation taken from
  // the start (exp(h ω) q_t), not composed onto the free state's: a free motion that turns a
  // node by radians (a lightened filopodium, its root not held) would otherwise leave the node
  // turned by exp(h Δω_c) exp(h ω_free) ≠ exp(h (ω_free + Δω_c)), a rotation the linearised
  // step never made. For positions the two are the same.
  const double h = time_step_s_;
  positions_ = step_start_positions_ + h * velocities_.topRows<3>();
  for (Eigen::Index i = 0; i < node_count(); ++i)
    rotations_[i] = rotate_spatially(step_start_rotations_[i], h * velocities_.col(i).tail<3>());
}

Vec3 BeamChain::rotation_since_step_start(Eigen::Index i) const {
  return time_step_s_ * velocities_.col(i).tail<3>();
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
  mark_step_start();
}

void BeamChain::set_tip_force(const Vec3& force_pn) {
  loads_.col(node_count() - 1).head<3>() = force_pn;
}

void BeamChain::set_external_load(Eigen::Index node, const Vec6& force_and_moment) {
  loads_.col(node) = force_and_moment;
}

Eigen::Index BeamChain::mass_floored_nodes() const {
  return std::count_if(masses_.begin(), masses_.end(),
                       [](const BeamNodeMass& m) { return m.floored; });
}

}  // namespace filosim
