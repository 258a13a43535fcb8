// How a filopodium relaxes: the medium's drag (beam_drag.h), the slowest mode of a clamped chain
// against the Euler–Bernoulli cantilever, the mass floor lowered until that mode is overdamped
// (beam_relaxation.h), and a tip force that flips direction: the chain settles to the mirrored
// elastica without overshooting it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "beam_test_support.h"
#include "mechanics/beam_chain.h"
#include "mechanics/beam_drag.h"
#include "mechanics/mode_damping.h"
#include "support/elastica.h"

namespace filosim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kStep = 0.01;                                   // s
constexpr double kLength = 3.5, kRadius = 0.06, kSegments = 35;  // µm, µm, elements

BeamChain slender_chain(const BeamChainSettings& settings) {
  const test::ChainShape shape = test::straight_chain(kSegments, kLength / kSegments);
  return BeamChain(shape.positions, shape.rotations, kRadius, test::paper_filopodium_material(),
                   settings);
}

double bending_rigidity() {
  return test::paper_filopodium_material().young_pa * kPi * std::pow(kRadius, 4) / 4;
}

TEST(ModeDamping, TimeConstantsAndRatiosOfClosedForms) {
  // s² + 3s + 2 = (s + 1)(s + 2): overdamped, slower root −1.
  const ModeDamping over{1.0, 3.0, 2.0};
  EXPECT_NEAR(over.time_constant_s(), 1.0, 1e-15);
  EXPECT_NEAR(over.damping_ratio(), 3.0 / (2 * std::sqrt(2.0)), 1e-15);
  EXPECT_TRUE(over.overdamped());
  // s² + s + 1: underdamped, envelope e^(−t/2).
  const ModeDamping under{1.0, 1.0, 1.0};
  EXPECT_NEAR(under.time_constant_s(), 2.0, 1e-15);
  EXPECT_FALSE(under.overdamped());
  // Massless: a first-order relaxation c/k.
  EXPECT_NEAR((ModeDamping{0.0, 0.5, 2.0}.time_constant_s()), 0.25, 1e-15);
}

TEST(BeamDrag, ResistiveForceTheoryOnRigidMotions) {
  const double mu = 1e-3;
  const SlenderRodDrag d = slender_rod_drag(mu, kLength, kRadius);
  const double log_aspect = std::log(kLength / (2 * kRadius));
  EXPECT_NEAR(d.along, 2 * kPi * mu / (log_aspect - 0.2), 1e-18);
  EXPECT_NEAR(d.across, 4 * kPi * mu / (log_aspect + 0.84), 1e-18);
  EXPECT_NEAR(d.spin, 4 * kPi * mu * kRadius * kRadius, 1e-20);
  // A translation of the whole chain along and across it meets ξ L.
  const test::ChainShape shape = test::straight_chain(kSegments, kLength / kSegments);
  const std::vector<Mat6> blocks = beam_drag_blocks(shape.positions, d);
  Vec6 along = Vec6::Zero(), across = Vec6::Zero(), spin = Vec6::Zero();
  for (const Mat6& b : blocks) {
    along += b * (Vec6() << 1, 0, 0, 0, 0, 0).finished();
    across += b * (Vec6() << 0, 1, 0, 0, 0, 0).finished();
    spin += b * (Vec6() << 0, 0, 0, 1, 0, 0).finished();
  }
  EXPECT_NEAR(along[0], d.along * kLength, 1e-12 * d.along * kLength);
  EXPECT_NEAR(across[1], d.across * kLength, 1e-12 * d.across * kLength);
  EXPECT_NEAR(spin[3], d.spin * kLength, 1e-12 * d.spin * kLength);
  EXPECT_NEAR(across[0], 0.0, 1e-18);
  // No medium, no drag; a stubby rod keeps a positive logarithm.
  EXPECT_FALSE(slender_rod_drag(0.0, kLength, kRadius).any());
  EXPECT_GT(slender_rod_drag(mu, 0.2, 0.15).along, 0.0);
}

TEST(BeamDrag, IsImplicitInTheFreeMotion) {
  // A straight chain sliding along its axis: K v = 0, and node i (mass m_i, length share ℓ_i)
  // meets ξ∥ ℓ_i, so ((1 + h r_M) m_i + h ξ∥ ℓ_i) Δv = −h (r_M m_i + ξ∥ ℓ_i) v, i.e.
  // v ← m_i v / ((1 + h r_M) m_i + h ξ∥ ℓ_i). With the floor whole m_i and ℓ_i are in the same
  // ratio at every node, so the new velocity is rigid again and K Δv = 0 holds. A viscosity of
  // 1 Pa·s makes the drag a few per cent of the inertia.
  BeamChain chain = slender_chain({kStep, 0.01, 0.0, 1.0});
  Matrix6X v = Matrix6X::Zero(6, chain.node_count());
  v.row(0).setConstant(0.5);  // µm/s along the chain (world x)
  chain.set_state(chain.positions(), chain.rotations(), v);
  ASSERT_EQ(chain.free_motion(), StepStatus::ok);
  const double rm = test::paper_filopodium_material().rayleigh_mass_per_s;
  const double l = kLength / kSegments;
  for (Eigen::Index i = 0; i < chain.node_count(); ++i) {
    const double share = (i == 0 || i + 1 == chain.node_count()) ? l / 2 : l;
    const double m = chain.node_mass(i).mass_mg;
    const double expected = 0.5 * m / ((1 + kStep * rm) * m + kStep * chain.drag().along * share);
    EXPECT_NEAR(chain.velocities()(0, i), expected, 1e-10 * expected) << i;
    EXPECT_NEAR(chain.velocities().col(i).tail<5>().norm(), 0.0, 1e-10) << i;
  }
  EXPECT_LT(chain.velocities()(0, 5), 0.99 * 0.5 / (1 + kStep * rm));  // the drag is felt
}

TEST(BeamRelaxation, SlowestClampedModeIsTheCantileversFirstBendingMode) {
  // Physical masses (no floor): ω₁² = 1.8751⁴ EI / (μ L⁴), μ = ρ π r²; the Timoshenko chain
  // (L/r = 58, rotary inertia and shear included, lumped masses) within 1 %.
  const BeamChain chain = slender_chain({kStep, 0.0, 0.0, 0.0});
  ASSERT_TRUE(chain.slowest_mode().has_value());
  const double mu = test::paper_filopodium_material().density_mg_per_um3 * kPi * kRadius * kRadius;
  const double expected = std::pow(1.8751, 4) * bending_rigidity() / (mu * std::pow(kLength, 4));
  const ModeDamping& mode = *chain.slowest_mode();
  std::printf("clamped chain, physical masses: omega^2 %.6g, Euler-Bernoulli %.6g\n",
              mode.stiffness / mode.mass, expected);
  EXPECT_NEAR(mode.stiffness / mode.mass, expected, 0.01 * expected);
}

TEST(BeamRelaxation, TheFloorIsLoweredUntilTheSlowestModeIsOverdamped) {
  const BeamChain whole = slender_chain({kStep, 0.01, 0.0, 1e-3});
  const BeamChain lowered = slender_chain({kStep, 0.01, 2.0, 1e-3});
  ASSERT_TRUE(whole.slowest_mode() && lowered.slowest_mode());
  std::printf(
      "slender chain: whole floor damping ratio %.3f (%.3g s), lowered by %.4f: %.3f (%.3g s)\n",
      whole.slowest_mode()->damping_ratio(), whole.slowest_mode()->time_constant_s(),
      lowered.floor_scale(), lowered.slowest_mode()->damping_ratio(),
      lowered.slowest_mode()->time_constant_s());
  EXPECT_EQ(whole.floor_scale(), 1.0);
  EXPECT_LT(whole.slowest_mode()->damping_ratio(), 1.0);
  EXPECT_LT(lowered.floor_scale(), 0.1);
  EXPECT_GE(lowered.slowest_mode()->damping_ratio(), 2.0);
  EXPECT_LT(lowered.slowest_mode()->damping_ratio(), 2.01);  // the largest floor that reaches it
  // The lowered floor is still far above the physical mass, and the node masses scale together.
  const BeamChain physical = slender_chain({kStep, 0.0, 0.0, 0.0});
  for (const Eigen::Index i : {Eigen::Index{5}, Eigen::Index{20}}) {
    const double excess = whole.node_mass(i).mass_mg - physical.node_mass(i).mass_mg;
    EXPECT_NEAR(lowered.node_mass(i).mass_mg,
                physical.node_mass(i).mass_mg + lowered.floor_scale() * excess, 1e-12 * excess);
    EXPECT_GT(lowered.node_mass(i).mass_mg, 1e3 * physical.node_mass(i).mass_mg);
  }
  // No damping anywhere: nothing to lower the floor against, it stays whole.
  Material undamped = test::paper_filopodium_material();
  undamped.rayleigh_mass_per_s = undamped.rayleigh_stiffness_s = 0.0;
  const test::ChainShape shape = test::straight_chain(kSegments, kLength / kSegments);
  const BeamChain bare(shape.positions, shape.rotations, kRadius, undamped,
                       {kStep, 0.01, 2.0, 0.0});
  EXPECT_EQ(bare.floor_scale(), 1.0);
  EXPECT_FALSE(bare.slowest_mode()->overdamped());
}

TEST(BeamSettling, AFlippedTipForceSettlesToTheMirroredElasticaWithoutOvershoot) {
  BeamChain chain =
      slender_chain(BeamChainSettings{.time_step_s = kStep, .min_damping_ratio = 2.0});
  const double alpha = 0.5;
  const double force = alpha * bending_rigidity() / (kLength * kLength);
  const double target = kLength * test::elastica_tip(alpha).y();
  const Vec3 root_x = chain.positions().col(0);
  const Quat root_q = chain.rotations()[0];
  const Eigen::Index tip = chain.node_count() - 1;
  const int half = static_cast<int>(std::lround(1.5 / kStep));
  std::vector<double> y;  // tip deflection along the first force [µm]
  for (int s = 0; s < 2 * half; ++s) {
    chain.set_tip_force(Vec3(0, s < half ? force : -force, 0));
    ASSERT_EQ(test::step_clamped(chain, kStep, root_x, root_q), StepStatus::ok);
    y.push_back(chain.positions()(1, tip) - root_x.y());
  }
  const int one_second = static_cast<int>(std::lround(1.0 / kStep));
  double before = 0, after = 0, beyond = 0;  // largest errors from 1 s after each change
  for (int s = one_second - 1; s < half; ++s) before = std::max(before, std::abs(y[s] - target));
  for (int s = half + one_second - 1; s < 2 * half; ++s)
    after = std::max(after, std::abs(y[s] + target));
  for (int s = half; s < 2 * half; ++s) beyond = std::max(beyond, -y[s] - std::abs(y.back()));
  std::printf(
      "flip: elastica %.4f L; from 1 s within %.2e L before and %.2e L after the flip; "
      "beyond the mirrored deflection by %.3f %%\n",
      target / kLength, before / kLength, after / kLength, 100 * beyond / std::abs(y.back()));
  EXPECT_LT(before, 0.005 * kLength);
  EXPECT_LT(after, 0.005 * kLength);
  EXPECT_LT(beyond, 0.01 * std::abs(y.back()));
}

}  // namespace
}  // namespace filosim
