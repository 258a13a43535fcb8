// Closed forms on a cantilever clamped at node 0: Timoshenko tip deflection
// of a stubby beam, the large-deflection elastica, and torsion. The small-deflection and
// torsion cases are reached by stepping the chain's dynamics to rest with the root held by
// exact constraint impulses (the constraint layer's path: free motion, compliance, impulse);
// the elastica by Newton iterations with the consistent tangent, which converge in a few
// iterations where the quasi-static dynamics of a long, floored chain would need thousands of
// steps.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "beam_test_support.h"
#include "mechanics/beam_chain.h"
#include "mechanics/rotation.h"
#include "support/elastica.h"

namespace filosim {
namespace {

constexpr double kRadius = 0.15;  // µm
constexpr double kStep = 0.01;    // s
constexpr double kFloor = 0.01;   // min_mass_ratio

BeamChain make_chain(const test::ChainShape& shape) {
  return BeamChain(shape.positions, shape.rotations, kRadius, test::paper_filopodium_material(),
                   BeamChainSettings{.time_step_s = kStep, .min_mass_ratio = kFloor});
}

TEST(BeamCantilever, StubbyTipDeflectionIsTimoshenkosWithShear) {
  // L/r = 4. δ = PL³/(3EI) + PL/(κGA); Euler–Bernoulli's PL³/(3EI) misses the shear part.
  const double length = 4 * kRadius, load = 0.1;  // µm, pN
  BeamChain chain = make_chain(test::straight_chain(6, length / 6));
  chain.set_tip_force(Vec3(0, load, 0));
  const int steps = test::relax_clamped(chain, kStep, 1e-14, 1e-12, 20000);
  ASSERT_GT(steps, 0);
  const BeamSection& s = chain.section();
  const double bending = load * std::pow(length, 3) / (3 * s.bending_rigidity_pn_um2());
  const double timoshenko = bending + load * length / s.shear_rigidity_pn();
  const Vec3 tip = chain.positions().col(6);
  const double deflection = tip.y();
  RecordProperty("tip_deflection_um", std::to_string(deflection));
  RecordProperty("timoshenko_um", std::to_string(timoshenko));
  EXPECT_NEAR(deflection, timoshenko, 5e-3 * timoshenko);
  EXPECT_GT(std::abs(deflection - bending) / bending, 0.10);  // shear matters here
  std::printf(
      "stubby cantilever (%d steps to rest): tip %.6e um, Timoshenko %.6e um (rel. error %.2e), "
      "Euler-Bernoulli %.6e um (%.1f %% off)\n",
      steps, deflection, timoshenko, std::abs(deflection - timoshenko) / timoshenko, bending,
      100 * std::abs(deflection - bending) / deflection);
}

TEST(BeamCantilever, TorsionAngleIsTLOverGJ) {
  const double length = 2.0, angle = 0.3;  // µm, rad
  BeamChain chain = make_chain(test::straight_chain(8, length / 8));
  const double torque = angle * chain.section().torsional_rigidity_pn_um2() / length;
  Vec6 load = Vec6::Zero();
  load(3) = torque;
  chain.set_external_load(8, load);
  const int steps = test::relax_clamped(chain, kStep, 1e-14, 1e-12, 20000);
  ASSERT_GT(steps, 0);
  const Vec3 turn = rotation_difference(chain.rotations()[8], Quat::Identity());
  std::printf("torsion (%d steps to rest): tip angle %.9f rad, TL/GJ %.9f rad\n", steps, turn.x(),
              angle);
  EXPECT_NEAR(turn.x(), angle, 5e-3 * angle);
  EXPECT_LT(turn.tail<2>().norm(), 1e-6 * angle);
}

TEST(BeamCantilever, ElasticaRecoversTheClassicalTipForAlphaOne) {
  // Bisshopp & Drucker (1945): α = 1 gives a tip deflection of 0.3017 L.
  EXPECT_NEAR(test::elastica_tip(1.0).y(), 0.3017, 1e-4);
}

TEST(BeamCantilever, LargeDeflectionMatchesTheElastica) {
  // A slender beam (L/r ≈ 67) so that shear and stretch are small next to bending. What is left
  // of the miss (~1e-3 L at α = 10) is mostly them: P/EA and P/κGA are ~1e-3 there, and
  // doubling the elements changes the miss by only ~2e-4 L.
  const double length = 10.0;
  const int elements = 20;
  for (const double alpha : {1.0, 3.0, 10.0}) {
    BeamChain chain = make_chain(test::straight_chain(elements, length / elements));
    const double load = alpha * chain.section().bending_rigidity_pn_um2() / (length * length);
    chain.set_tip_force(Vec3(0, load, 0));
    const double residual = test::solve_static_clamped(chain, 4);
    EXPECT_LT(residual, 1e-8 * load);
    const Eigen::Vector2d expected = length * test::elastica_tip(alpha);
    const Vec3 tip = chain.positions().col(elements);
    const double miss = (tip.head<2>() - expected).norm();
    std::printf(
        "elastica PL^2/EI = %4.1f: tip (%.5f, %.5f) um, elastica (%.5f, %.5f) um, "
        "miss %.2e L\n",
        alpha, tip.x(), tip.y(), expected.x(), expected.y(), miss / length);
    EXPECT_LT(miss, 0.01 * length) << alpha;
    EXPECT_LT(std::abs(tip.z()), 1e-9 * length);
  }
}

TEST(BeamCantilever, DynamicsComeToRestAtTheNewtonEquilibrium) {
  // The step uses the Gauss–Newton tangent and holds the root by constraint impulses; at rest it
  // must sit on the same discrete equilibrium f_ext + f_el = 0 as Newton with the consistent
  // tangent and an eliminated root. Large deflection (PL²/EI = 3), 10 elements.
  const double length = 10.0;
  const test::ChainShape shape = test::straight_chain(10, length / 10);
  BeamChain stepped = make_chain(shape), newton = make_chain(shape);
  const Vec3 tip_force(0, 3.0 * stepped.section().bending_rigidity_pn_um2() / (length * length), 0);
  stepped.set_tip_force(tip_force);
  newton.set_tip_force(tip_force);
  const int steps = test::relax_clamped(stepped, kStep, 1e-10, 1e-10, 50000);
  ASSERT_GT(steps, 0);
  ASSERT_LT(test::solve_static_clamped(newton, 5), 1e-8 * tip_force.norm());
  const double gap = (stepped.positions() - newton.positions()).colwise().norm().maxCoeff();
  std::printf("dynamics at rest after %d steps (%.0f s): %.2e L from the Newton equilibrium\n",
              steps, steps * kStep, gap / length);
  EXPECT_LT(gap, 1e-6 * length);
}

}  // namespace
}  // namespace filosim
