// A pinned filopodium under a tip force (scenes/validation/pinned_swing.toml) swings about its
// root like a rigid pendulum of its own (floored) node masses and settles along the force,
// with every step's projected Gauss–Seidel converging.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "mechanics/beam_chain.h"
#include "sim/mechanical_model.h"
#include "sim_fixtures.h"

namespace filosim {
namespace {

// Complete elliptic integral of the first kind K(k) by the arithmetic–geometric mean.
double elliptic_k(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 30; ++i) {
    const double m = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = m;
  }
  return std::numbers::pi / (2.0 * a);
}

// Moment of inertia of the chain's nodes about an axis through node 0 perpendicular to the
// chain (`axis`, world), from the masses the chain itself uses [mg·µm²].
double pivot_inertia(const BeamChain& chain, const Vec3& axis) {
  double inertia = 0.0;
  for (Eigen::Index i = 1; i < chain.node_count(); ++i) {
    const BeamNodeMass& m = chain.node_mass(i);
    const Vec3 r = chain.positions().col(i) - chain.positions().col(0);
    inertia += m.mass_mg * (r - r.dot(axis) * axis).squaredNorm();
    const Mat3 rot = chain.rotations()[static_cast<std::size_t>(i)].toRotationMatrix();
    inertia += axis.dot(rot * m.inertia_local * rot.transpose() * axis);
  }
  return inertia;
}

TEST(PinnedSwing, SwingsLikeAPendulumAndSettlesAlongTheForce) {
  test::SceneRun run(test::validation_scene("pinned_swing.toml"));
  const Scene& scene = run.scene();
  const FilopodiumGeometry& fil = run.geometry().filopodia.at(0);
  ASSERT_EQ(fil.root, RootKind::pinned);
  const double h = scene.info.time_step_s;
  const Vec3 force = fil.tip_force_pn * fil.tip_force.direction_vector.normalized();
  const Vec3 start = (fil.rest_positions.rightCols<1>() - fil.rest_positions.col(0)).normalized();
  const Vec3 axis = start.cross(force).normalized();
  const double length = (fil.rest_positions.rightCols<1>() - fil.rest_positions.col(0)).norm();

  const BeamChain reference(fil, scene.material(fil.material), beam_chain_settings(scene, fil));
  const double inertia = pivot_inertia(reference, axis);
  const double amplitude = std::acos(start.dot(force.normalized()));
  const double period =
      4.0 * elliptic_k(std::sin(amplitude / 2)) * std::sqrt(inertia / (force.norm() * length));

  std::vector<double> angle;  // signed, from the force direction, in the swing plane
  int iterations_max = 0, unconverged = 0;
  double iterations_sum = 0;
  for (long s = 0; s < total_steps(scene); ++s) {
    const StepRecord& r = run.sim().step();
    iterations_max = std::max(iterations_max, r.pgs_iterations);
    iterations_sum += r.pgs_iterations;
    unconverged += !r.pgs_converged;
    const Frame f = run.now();
    const Mat3X& x = f.filopodium_positions[0];
    const Vec3 d = (x.rightCols<1>() - x.col(0)).normalized();
    const Vec3 fhat = force.normalized();
    angle.push_back(std::atan2(axis.dot(fhat.cross(d)), fhat.dot(d)));
  }
  // Upward zero crossings of the angle, interpolated: one per period.
  std::vector<double> crossings;
  for (std::size_t i = 1; i < angle.size(); ++i) {
    if (angle[i - 1] < 0 && angle[i] >= 0) {
      crossings.push_back(h * (static_cast<double>(i) + angle[i - 1] / (angle[i - 1] - angle[i])));
    }
  }
  ASSERT_GE(crossings.size(), 2u);
  const double measured = crossings[1] - crossings[0];
  const std::size_t last_second = angle.size() - static_cast<std::size_t>(1.0 / h);
  double late = 0.0;
  for (std::size_t i = last_second; i < angle.size(); ++i)
    late = std::max(late, std::abs(angle[i]));
  const double deg = 180.0 / std::numbers::pi;
  std::printf(
      "pinned swing: pivot inertia %.4g mg um^2, pendulum period %.3f s, measured "
      "%.3f s; %zu swings; amplitude %.1f deg, |angle| over the last second <= %.3f deg; PGS "
      "sweeps mean "
      "%.1f, max %d, unconverged steps %d of %zu\n",
      inertia, period, measured, crossings.size(), amplitude * deg, late * deg,
      iterations_sum / static_cast<double>(angle.size()), iterations_max, unconverged,
      angle.size());
  EXPECT_EQ(unconverged, 0);
  EXPECT_LT(iterations_max, scene.solver.max_iterations / 10);
  EXPECT_NEAR(measured, period, 0.1 * period);
  // The swing decays (implicit Euler and Rayleigh mass damping), and only decays.
  EXPECT_LT(late, 0.25 * amplitude);
}

// solver.filopodium_min_damping_ratio lightens a clamped filopodium, not a pinned one: its
// hinge is held by nothing elastic, and lightened it would swing by radians per step
// (mechanical_model.h, docs/scene-format.md).
TEST(PinnedSwing, APinnedRootKeepsItsFloorWholeUnderADampingTarget) {
  Scene scene = test::validation_scene("pinned_swing.toml");
  scene.solver.filopodium_min_damping_ratio = 2.0;
  test::SceneRun run(scene);  // its filopodium material has r_K = 0.1 s for the target to act on
  FilopodiumGeometry fil = run.geometry().filopodia.at(0);
  ASSERT_EQ(fil.root, RootKind::pinned);
  const BeamChain pinned(fil, scene.material(fil.material), beam_chain_settings(scene, fil));
  EXPECT_EQ(pinned.floor_scale(), 1.0);
  fil.root = RootKind::clamped;
  const BeamChain clamped(fil, scene.material(fil.material), beam_chain_settings(scene, fil));
  EXPECT_LT(clamped.floor_scale(), 1.0);
}

}  // namespace
}  // namespace filosim
