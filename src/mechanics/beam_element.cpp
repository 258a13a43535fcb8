#include "mechanics/beam_element.h"

#include <unsupported/Eigen/AutoDiff>

#include <cassert>

#include "mechanics/beam_kinematics.h"

namespace filosim {

BeamElementRest make_beam_element_rest(const BeamSection& section, const BeamElementState& rest) {
  BeamElementRest r;
  const Vec3 chord = rest.xb - rest.xa;
  r.length_um = chord.norm();
  assert(r.length_um > 0);
  Quat qb = rest.qb;
  double sum_norm = 0.0;
  const Quat mean = triad_mean<double>(rest.qa, qb, sum_norm);
  assert(mean.toRotationMatrix().col(0).dot(chord) > 0);
  const Quat frame = corotational_frame<double>(chord / r.length_um, mean);
  r.offset_a = rest.qa.conjugate() * frame;
  r.offset_b = rest.qb.conjugate() * frame;
  r.stiffness = timoshenko_deformational_stiffness(section, r.length_um);
  return r;
}

BeamKinematics beam_kinematics(const BeamElementRest& rest, const BeamElementState& state) {
  const BeamKinematicsT<double> k = beam_kinematics_generic<double>(
      rest.length_um, rest.offset_a, rest.offset_b, state.xa, state.qa, state.xb, state.qb);
  return {k.deformation, k.jacobian};
}

double beam_energy(const BeamElementRest& rest, const BeamElementState& state) {
  const Vec7 d = beam_kinematics(rest, state).deformation;
  return 0.5 * d.dot(rest.stiffness * d);
}

Vec12 beam_energy_gradient(const BeamElementRest& rest, const BeamElementState& state) {
  const BeamKinematics k = beam_kinematics(rest, state);
  return k.jacobian.transpose() * (rest.stiffness * k.deformation);
}

Mat12 beam_gauss_newton_stiffness(const BeamElementRest& rest, const BeamElementState& state) {
  const BeamKinematics k = beam_kinematics(rest, state);
  return k.jacobian.transpose() * rest.stiffness * k.jacobian;
}

BeamElementEvaluation beam_evaluate(const BeamElementRest& rest, const BeamElementState& state) {
  const BeamKinematics k = beam_kinematics(rest, state);
  const Vec7 stress = rest.stiffness * k.deformation;
  BeamElementEvaluation e;
  e.energy = 0.5 * k.deformation.dot(stress);
  e.gradient = k.jacobian.transpose() * stress;
  const Mat7x12 kb = rest.stiffness * k.jacobian;
  e.stiffness.noalias() = k.jacobian.transpose() * kb;
  return e;
}

Mat12 beam_consistent_stiffness(const BeamElementRest& rest, const BeamElementState& state) {
  // Forward-mode differentiation of ∇E = Bᵀ K̄ d in the 12 perturbation directions, at δ = 0:
  // x → x + δx and q → exp(δθ) q (rotation_exp is smooth at 0, derivatives included).
  using AD = Eigen::AutoDiffScalar<Vec12>;
  const auto variable = [](double value, int index) { return AD(value, 12, index); };
  Vec3T<AD> xa, xb, da, db;
  for (int i = 0; i < 3; ++i) {
    xa(i) = variable(state.xa(i), i);
    da(i) = variable(0.0, 3 + i);
    xb(i) = variable(state.xb(i), 6 + i);
    db(i) = variable(0.0, 9 + i);
  }
  const QuatT<AD> qa = rotation_exp(da) * state.qa.cast<AD>();
  const QuatT<AD> qb = rotation_exp(db) * state.qb.cast<AD>();
  const BeamKinematicsT<AD> k =
      beam_kinematics_generic<AD>(rest.length_um, rest.offset_a, rest.offset_b, xa, qa, xb, qb);
  const Eigen::Matrix<AD, 7, 1> stress = rest.stiffness.cast<AD>() * k.deformation;
  const Eigen::Matrix<AD, 12, 1> gradient = k.jacobian.transpose() * stress;
  Mat12 tangent;
  for (int i = 0; i < 12; ++i) tangent.row(i) = gradient(i).derivatives().transpose();
  return tangent;
}

}  // namespace filosim
