#include "beam_test_support.h"

#include "mechanics/rotation.h"

namespace filosim::test {

Material paper_filopodium_material() {
  Material m;
  m.name = "filopodium";
  m.young_pa = 500e3;
  m.poisson = 0.4;
  m.density_mg_per_um3 = 1e-9;
  m.rayleigh_mass_per_s = 0.1;
  m.rayleigh_stiffness_s = 0.1;
  return m;
}

ChainShape straight_chain(int n_elements, double segment_um) {
  ChainShape c;
  c.positions.resize(3, n_elements + 1);
  for (int i = 0; i <= n_elements; ++i) c.positions.col(i) = Vec3(i * segment_um, 0, 0);
  c.rotations.assign(n_elements + 1, Quat::Identity());
  return c;
}

ChainShape arc_chain(int n_elements, double segment_um, double total_turn_rad) {
  ChainShape c;
  c.positions.resize(3, n_elements + 1);
  c.positions.col(0).setZero();
  const double turn = total_turn_rad / n_elements;
  for (int i = 0; i < n_elements; ++i) {
    // The chord of element i points halfway between the tangents at its ends.
    const double chord_angle = (i + 0.5) * turn;
    c.positions.col(i + 1) =
        c.positions.col(i) + segment_um * Vec3(std::cos(chord_angle), std::sin(chord_angle), 0);
  }
  for (int i = 0; i <= n_elements; ++i)
    c.rotations.emplace_back(Eigen::AngleAxisd(i * turn, Vec3::UnitZ()));
  return c;
}

BeamElementState perturbed(const BeamElementState& s, const VecX& delta) {
  BeamElementState p;
  p.xa = s.xa + delta.segment<3>(0);
  p.qa = rotate_spatially(s.qa, delta.segment<3>(3));
  p.xb = s.xb + delta.segment<3>(6);
  p.qb = rotate_spatially(s.qb, delta.segment<3>(9));
  return p;
}

Quat random_rotation(RandomStream& rng, double max_angle_rad) {
  return Quat(Eigen::AngleAxisd(rng.uniform(0.0, max_angle_rad), rng.unit_vector()));
}

BeamElementState moved_rigidly(const BeamElementState& s, const Quat& rotation, const Vec3& shift) {
  return {rotation * s.xa + shift, rotation * s.qa, rotation * s.xb + shift, rotation * s.qb};
}

}  // namespace filosim::test
