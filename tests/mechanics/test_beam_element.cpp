// The invariant suite of the corotational beam element and its derivatives
// against finite differences (item 2), at large rotations.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <numbers>

#include "beam_test_support.h"
#include "mechanics/beam_element.h"
#include "mechanics/rotation.h"
#include "support/finite_difference.h"

namespace filosim {
namespace {

using test::perturbed;

constexpr double kSegment = 0.25;  // µm
constexpr double kRadius = 0.15;   // µm
constexpr double kPi = std::numbers::pi;

BeamSection paper_section() {
  const Material m = test::paper_filopodium_material();
  return circular_beam_section(kRadius, m.young_pa, m.poisson);
}

/// A rest element: straight, or cut from an arc (node frames turned by ±turn/2 about the
/// binormal relative to the chord), placed and oriented at random.
BeamElementState random_rest(RandomStream& rng, double turn_rad) {
  const test::ChainShape arc = test::arc_chain(1, kSegment, turn_rad);
  const BeamElementState local{arc.positions.col(0), arc.rotations[0], arc.positions.col(1),
                               arc.rotations[1]};
  return test::moved_rigidly(local, test::random_rotation(rng, kPi), rng.unit_vector());
}

/// A large deformation of `rest`: stretch up to 10 %, lateral moves up to 20 % of L, nodal
/// rotations up to 0.6 rad, then a rigid rotation of up to 179°.
BeamElementState random_deformed(RandomStream& rng, const BeamElementState& rest) {
  BeamElementState s = rest;
  s.xb = s.xa + (s.xb - s.xa) * (1.0 + rng.uniform(-0.1, 0.1)) +
         0.2 * kSegment * rng.uniform() * rng.unit_vector();
  s.qa = rotate_spatially(s.qa, rng.uniform(0.0, 0.6) * rng.unit_vector());
  s.qb = rotate_spatially(s.qb, rng.uniform(0.0, 0.6) * rng.unit_vector());
  return test::moved_rigidly(s, test::random_rotation(rng, 179.0 / 180.0 * kPi), rng.unit_vector());
}

struct Case {
  BeamElementRest rest;
  BeamElementState state;
};

std::vector<Case> random_cases(const char* name, int count) {
  RandomStream rng = RandomStream(2024).child(name);
  std::vector<Case> cases;
  for (int i = 0; i < count; ++i) {
    const BeamElementState rest = random_rest(rng, i % 2 == 0 ? 0.0 : 0.5);
    cases.push_back({make_beam_element_rest(paper_section(), rest), random_deformed(rng, rest)});
  }
  return cases;
}

TEST(BeamElement, ForceIsTheExactGradientOfTheEnergy) {
  for (const Case& c : random_cases("gradient", 20)) {
    const auto energy = [&](const VecX& d) { return beam_energy(c.rest, perturbed(c.state, d)); };
    EXPECT_TRUE(test::gradient_matches_finite_differences(
        energy, beam_energy_gradient(c.rest, c.state), 1e-6, 1e-6));
  }
}

TEST(BeamElement, ConsistentTangentIsTheDerivativeOfTheForce) {
  for (const Case& c : random_cases("tangent", 20)) {
    const auto gradient = [&](const VecX& d) -> VecX {
      return beam_energy_gradient(c.rest, perturbed(c.state, d));
    };
    EXPECT_TRUE(test::jacobian_matches_finite_differences(
        gradient, beam_consistent_stiffness(c.rest, c.state), 1e-6, 1e-4));
  }
}

TEST(BeamElement, ConsistentTangentIsNotSymmetricUnderLoad) {
  // With spatial rotation perturbations the tangent's antisymmetric part is fixed by the
  // moments alone: K_c − K_cᵀ = −[∇_θ E]× on each node's rotation block and 0 elsewhere, since
  // exp(δ)exp(δ') = exp(δ + δ' + ½ δ×δ' + …). Loaded elements have moments, so K_c ≠ K_cᵀ.
  for (const Case& c : random_cases("asymmetry", 10)) {
    const Mat12 k = beam_consistent_stiffness(c.rest, c.state);
    const Vec12 g = beam_energy_gradient(c.rest, c.state);
    Mat12 expected = Mat12::Zero();
    expected.block<3, 3>(3, 3) = -skew<double>(g.segment<3>(3));
    expected.block<3, 3>(9, 9) = -skew<double>(g.segment<3>(9));
    EXPECT_GT(expected.norm(), 1.0);
    EXPECT_TRUE(test::matrices_near(k - k.transpose(), expected, 1e-9 * k.norm()));
  }
}

TEST(BeamElement, ZeroForceAtRestAndUnderRigidMotions) {
  RandomStream rng = RandomStream(2024).child("rigid");
  const BeamSection section = paper_section();
  const double force_scale = section.axial_rigidity_pn();
  for (const double turn : {0.0, 0.5, 1.2}) {
    const BeamElementState rest = random_rest(rng, turn);
    const BeamElementRest r = make_beam_element_rest(section, rest);
    for (const double angle_deg : {0.0, 30.0, 90.0, 135.0, 179.0}) {
      const Quat R(Eigen::AngleAxisd(angle_deg / 180.0 * kPi, rng.unit_vector()));
      const BeamElementState moved = test::moved_rigidly(rest, R, 3.0 * rng.unit_vector());
      EXPECT_LT(beam_energy_gradient(r, moved).norm(), 1e-12 * force_scale)
          << "turn " << turn << ", rotation " << angle_deg << " deg";
      EXPECT_LT(beam_energy(r, moved), 1e-24 * force_scale * kSegment);
    }
  }
}

TEST(BeamElement, ForceIsObjective) {
  RandomStream rng = RandomStream(2024).child("objective");
  for (const Case& c : random_cases("objective", 5)) {
    const Quat R = test::random_rotation(rng, 179.0 / 180.0 * kPi);
    const BeamElementState moved = test::moved_rigidly(c.state, R, rng.unit_vector());
    const Vec12 g = beam_energy_gradient(c.rest, c.state);
    Vec12 rotated;
    for (int k = 0; k < 4; ++k) rotated.segment<3>(3 * k) = R * g.segment<3>(3 * k);
    EXPECT_TRUE(test::matrices_near(beam_energy_gradient(c.rest, moved), rotated, 1e-9));
    EXPECT_NEAR(beam_energy(c.rest, moved), beam_energy(c.rest, c.state),
                1e-12 * beam_energy(c.rest, c.state));
  }
}

TEST(BeamElement, AssembledTangentIsSymmetricPsdAndExactWithoutStress) {
  RandomStream rng = RandomStream(2024).child("psd");
  for (const Case& c : random_cases("psd", 10)) {
    const Mat12 k = beam_gauss_newton_stiffness(c.rest, c.state);
    EXPECT_TRUE(test::matrices_near(k, k.transpose(), 1e-12 * k.norm()));
    const Eigen::SelfAdjointEigenSolver<Mat12> eig(k);
    EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-12 * k.norm());
    // Rank 7: the six rigid motions cost nothing.
    EXPECT_LT(eig.eigenvalues()(5), 1e-10 * k.norm());
    EXPECT_GT(eig.eigenvalues()(6), 1e-6 * k.norm());
  }
  const BeamSection section = paper_section();
  for (const double turn : {0.0, 0.7}) {
    const BeamElementState rest = random_rest(rng, turn);
    const BeamElementRest r = make_beam_element_rest(section, rest);
    for (const double angle_deg : {0.0, 90.0, 179.0}) {
      const Quat R(Eigen::AngleAxisd(angle_deg / 180.0 * kPi, rng.unit_vector()));
      const BeamElementState moved = test::moved_rigidly(rest, R, rng.unit_vector());
      const Mat12 k = beam_gauss_newton_stiffness(r, moved);
      EXPECT_TRUE(test::matrices_near(k, beam_consistent_stiffness(r, moved), 1e-9 * k.norm()));
    }
  }
}

TEST(BeamElement, TangentAtRestIsTheLinearTimoshenkoStiffness) {
  // A straight element at rest in any orientation R: K = diag(R,R,R,R) K_local diag(R,…)ᵀ.
  RandomStream rng = RandomStream(2024).child("linear");
  const BeamSection section = paper_section();
  const Mat12 local = timoshenko_local_stiffness(section, kSegment);
  for (int i = 0; i < 4; ++i) {
    const Quat R = test::random_rotation(rng, kPi);
    const BeamElementState rest{Vec3::Zero(), R, R * Vec3(kSegment, 0, 0), R};
    Mat12 T = Mat12::Zero();
    for (int b = 0; b < 4; ++b) T.block<3, 3>(3 * b, 3 * b) = R.toRotationMatrix();
    const Mat12 expected = T * local * T.transpose();
    const BeamElementRest r = make_beam_element_rest(section, rest);
    EXPECT_TRUE(test::matrices_near(beam_gauss_newton_stiffness(r, rest), expected,
                                    1e-10 * expected.norm()));
  }
}

TEST(BeamElement, EnergyOfPureModesMatchesClosedForms) {
  const BeamSection s = paper_section();
  const double L = kSegment;
  const BeamElementState rest{Vec3::Zero(), Quat::Identity(), Vec3(L, 0, 0), Quat::Identity()};
  const BeamElementRest r = make_beam_element_rest(s, rest);
  // Stretch by 5 %: ½ (EA/L) ū².
  BeamElementState stretched = rest;
  stretched.xb.x() *= 1.05;
  const double u = 0.05 * L;
  EXPECT_NEAR(beam_energy(r, stretched), 0.5 * s.axial_rigidity_pn() / L * u * u,
              1e-12 * s.axial_rigidity_pn() * L);
  // Twist by 1.3 rad (large: corotational torsion is exact): ½ (GJ/L) φ².
  BeamElementState twisted = rest;
  twisted.qb = Quat(Eigen::AngleAxisd(1.3, Vec3::UnitX()));
  EXPECT_NEAR(beam_energy(r, twisted), 0.5 * s.torsional_rigidity_pn_um2() / L * 1.3 * 1.3,
              1e-10 * s.torsional_rigidity_pn_um2() / L);
  // Pure bending, the nodes turned by ∓α/2 about z with the chord kept: ½ EI α² / L whatever
  // the shear parameter (uniform moment, no shear force).
  const double alpha = 0.8;
  BeamElementState bent = rest;
  bent.qa = Quat(Eigen::AngleAxisd(-alpha / 2, Vec3::UnitZ()));
  bent.qb = Quat(Eigen::AngleAxisd(alpha / 2, Vec3::UnitZ()));
  EXPECT_GT(shear_parameter(s, L), 1.0);
  EXPECT_NEAR(beam_energy(r, bent), 0.5 * s.bending_rigidity_pn_um2() * alpha * alpha / L,
              1e-10 * s.bending_rigidity_pn_um2() / L);
}

}  // namespace
}  // namespace filosim
