#pragma once
// The cross-section of a filopodium beam and the local linear Timoshenko stiffness of one
// element (paper Sect. 2.2: "linear co-rotational beam elements based on the Timoshenko
// formulation", parametrised by E, ν and the radius).
//
// Circular section of radius r: A = πr², I = πr⁴/4 about either transverse axis, J = πr⁴/2
// (torsion), shear coefficient κ = 6(1+ν)/(7+6ν) (Cowper 1966) and shear modulus
// G = E/(2(1+ν)). The element stiffness is Przemieniecki's (1968) two-node Timoshenko beam, exact
// for end loads, with the shear parameter φ = 12EI/(κGAL²); φ = 0 would be Euler–Bernoulli.
#include "common/types.h"

namespace filosim {

using Mat7 = Eigen::Matrix<double, 7, 7>;

struct BeamSection {
  double young_pa = 0.0;           ///< E [Pa], > 0
  double shear_modulus_pa = 0.0;   ///< G = E/(2(1+ν)) [Pa]
  double area_um2 = 0.0;           ///< A = πr² [µm²]
  double second_moment_um4 = 0.0;  ///< I = πr⁴/4, about each transverse axis [µm⁴]
  double polar_moment_um4 = 0.0;   ///< J = πr⁴/2, torsion constant of the circle [µm⁴]
  double shear_coefficient = 0.0;  ///< κ = 6(1+ν)/(7+6ν), Cowper's value for a circle

  double axial_rigidity_pn() const { return young_pa * area_um2; }                 ///< EA [pN]
  double bending_rigidity_pn_um2() const { return young_pa * second_moment_um4; }  ///< EI
  double torsional_rigidity_pn_um2() const { return shear_modulus_pa * polar_moment_um4; }
  double shear_rigidity_pn() const { return shear_coefficient * shear_modulus_pa * area_um2; }
};

/// The section of a circular beam. radius_um > 0, young_pa > 0, poisson in (−1, 0.5).
BeamSection circular_beam_section(double radius_um, double young_pa, double poisson);

/// φ = 12EI/(κGAL²) for an element of rest length length_um > 0.
double shear_parameter(const BeamSection& section, double length_um);

/// The 12×12 local stiffness of a straight Timoshenko element of rest length length_um, in the
/// element axes (x along the element), DoFs (u_a, θ_a, u_b, θ_b) with u displacements [µm] and
/// θ small rotations [rad]; symmetric positive semidefinite, its null space the 6 rigid modes.
Mat12 timoshenko_local_stiffness(const BeamSection& section, double length_um);

/// The same stiffness restricted to the corotational deformation modes d = (ū, θ_a, θ_b):
/// elongation ū of the chord and the two nodal rotations relative to the element frame, whose
/// x axis is the chord (so the transverse displacements of b relative to a vanish). SPD.
Mat7 timoshenko_deformational_stiffness(const BeamSection& section, double length_um);

}  // namespace filosim
