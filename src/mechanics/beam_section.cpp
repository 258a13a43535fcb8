#include "mechanics/beam_section.h"

#include <array>
#include <cassert>
#include <numbers>

namespace filosim {

BeamSection circular_beam_section(double radius_um, double young_pa, double poisson) {
  assert(radius_um > 0 && young_pa > 0 && poisson > -1 && poisson < 0.5);
  const double pi = std::numbers::pi;
  const double r2 = radius_um * radius_um;
  BeamSection s;
  s.young_pa = young_pa;
  s.shear_modulus_pa = young_pa / (2.0 * (1.0 + poisson));
  s.area_um2 = pi * r2;
  s.second_moment_um4 = pi * r2 * r2 / 4.0;
  s.polar_moment_um4 = pi * r2 * r2 / 2.0;
  s.shear_coefficient = 6.0 * (1.0 + poisson) / (7.0 + 6.0 * poisson);
  return s;
}

double shear_parameter(const BeamSection& section, double length_um) {
  assert(length_um > 0);
  return 12.0 * section.bending_rigidity_pn_um2() /
         (section.shear_rigidity_pn() * length_um * length_um);
}

Mat12 timoshenko_local_stiffness(const BeamSection& section, double length_um) {
  const double L = length_um;
  const double phi = shear_parameter(section, L);
  const double axial = section.axial_rigidity_pn() / L;
  const double torsion = section.torsional_rigidity_pn_um2() / L;
  const double c = section.bending_rigidity_pn_um2() / ((1.0 + phi) * L * L * L);
  Mat12 k = Mat12::Zero();
  const auto pair = [&k](int i, int j, double v) {
    k(i, j) = v;
    k(j, i) = v;
  };
  // Axial (u_x) and torsion (θ_x).
  pair(0, 0, axial);
  pair(6, 6, axial);
  pair(0, 6, -axial);
  pair(3, 3, torsion);
  pair(9, 9, torsion);
  pair(3, 9, -torsion);
  // Bending in the x–y plane (u_y, θ_z) and, with the opposite coupling sign, in the x–z plane
  // (u_z, θ_y): a positive θ_z raises u_y along x, a positive θ_y lowers u_z.
  for (const auto& [u, t, sign] : {std::array{1, 5, 1}, std::array{2, 4, -1}}) {
    pair(u, u, 12 * c);
    pair(u + 6, u + 6, 12 * c);
    pair(u, u + 6, -12 * c);
    pair(u, t, sign * 6 * c * L);
    pair(u, t + 6, sign * 6 * c * L);
    pair(u + 6, t, -sign * 6 * c * L);
    pair(u + 6, t + 6, -sign * 6 * c * L);
    pair(t, t, (4 + phi) * c * L * L);
    pair(t + 6, t + 6, (4 + phi) * c * L * L);
    pair(t, t + 6, (2 - phi) * c * L * L);
  }
  return k;
}

Mat7 timoshenko_deformational_stiffness(const BeamSection& section, double length_um) {
  const Mat12 k = timoshenko_local_stiffness(section, length_um);
  // d = (u_b,x, θ_a, θ_b) with node a at the origin and b on the local x axis.
  constexpr std::array<int, 7> dof = {6, 3, 4, 5, 9, 10, 11};
  Mat7 kd;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) kd(i, j) = k(dof[i], dof[j]);
  return kd;
}

}  // namespace filosim
