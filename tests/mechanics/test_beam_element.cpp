// The corotational beam element (mechanics/beam_element.h) at large rotations: its tangent's
// asymmetry under load, the linear Timoshenko stiffness at rest and the energies of pure modes
// (the invariants every element type is held to: element_invariants.h, instantiated here).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <numbers>

#include "beam_test_support.h"
#include "element_invariants.h"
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

struct BeamCase {
  BeamElementRest rest;
  BeamElementState state;
};

std::vector<BeamCase> random_cases(const char* name, int count) {
  RandomStream rng = RandomStream(2024).child(name);
  std::vector<BeamCase> cases;
  for (int i = 0; i < count; ++i) {
    const BeamElementState rest = random_rest(rng, i % 2 == 0 ? 0.0 : 0.5);
    cases.push_back({make_beam_element_rest(paper_section(), rest), random_deformed(rng, rest)});
  }
  return cases;
}

// The beam element for the invariant suite: 12 unknowns δ = (δx_a, δθ_a, δx_b, δθ_b), rotations
// spatial; beam_energy_gradient is ∇E, minus the force.
struct BeamTraits {
  static constexpr int kDofs = 12;
  using Case = BeamCase;
  static std::vector<Case> deformed() { return random_cases("invariants", 20); }
  static std::vector<Case> rigidly_moved() {
    RandomStream rng = RandomStream(2024).child("rigid");
    std::vector<Case> out;
    for (const double turn : {0.0, 0.5, 1.2}) {
      const BeamElementState rest = random_rest(rng, turn);
      const BeamElementRest r = make_beam_element_rest(paper_section(), rest);
      for (const double angle_deg : {0.0, 30.0, 90.0, 135.0, 179.0}) {
        const Quat R(Eigen::AngleAxisd(angle_deg / 180.0 * kPi, rng.unit_vector()));
        out.push_back({r, test::moved_rigidly(rest, R, 3.0 * rng.unit_vector())});
      }
    }
    return out;
  }
  static double energy(const Case& c, const VecX& d) {
    return beam_energy(c.rest, perturbed(c.state, d));
  }
  static VecX force(const Case& c, const VecX& d) {
    return -beam_energy_gradient(c.rest, perturbed(c.state, d));
  }
  static MatX consistent_tangent(const Case& c) {
    return beam_consistent_stiffness(c.rest, c.state);
  }
  static MatX assembled_tangent(const Case& c) {
    return beam_gauss_newton_stiffness(c.rest, c.state);
  }
  static Case moved(const Case& c, const Mat3& r, const Vec3& t) {
    return {c.rest, test::moved_rigidly(c.state, Quat(r), t)};
  }
  static VecX turned(const VecX& f, const Mat3& r) {
    VecX out(12);
    for (int k = 0; k < 4; ++k) out.segment<3>(3 * k) = r * f.segment<3>(3 * k);
    return out;
  }
  static double step(const Case&) { return 1e-6; }
  static double force_scale(const Case&) { return paper_section().axial_rigidity_pn(); }
};

INSTANTIATE_TYPED_TEST_SUITE_P(Beam, ElementInvariants, BeamTraits);

TEST(BeamElement, ConsistentTangentIsNotSymmetricUnderLoad) {
  // With spatial rotation perturbations the tangent's antisymmetric part is fixed by the
  // moments alone: K_c − K_cᵀ = −[∇_θ E]× on each node's rotation block and 0 elsewhere, since
  // exp(δ)exp(δ') = exp(δ + δ' + ½ δ×δ' + …). Loaded elements have moments, so K_c ≠ K_cᵀ.
  for (const BeamCase& c : random_cases("asymmetry", 10)) {
    const Mat12 k = beam_consistent_stiffness(c.rest, c.state);
    const Vec12 g = beam_energy_gradient(c.rest, c.state);
    Mat12 expected = Mat12::Zero();
    expected.block<3, 3>(3, 3) = -skew<double>(g.segment<3>(3));
    expected.block<3, 3>(9, 9) = -skew<double>(g.segment<3>(9));
    EXPECT_GT(expected.norm(), 1.0);
    EXPECT_TRUE(test::matrices_near(k - k.transpose(), expected, 1e-9 * k.norm()));
  }
}

// Without stress (rest, or rigidly moved) the assembled tangent is the consistent one.
TEST(BeamElement, AssembledTangentIsExactWithoutStress) {
  RandomStream rng = RandomStream(2024).child("psd");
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
