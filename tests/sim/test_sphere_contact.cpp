// Two spheres pushed together by their cores (scenes/validation/two_spheres_contact.toml): no
// interpenetration by an independent audit of the surfaces, and a contact force that rises
// smoothly while the cores approach.
//
// The force is Σλ/h of the step: during the approach it carries the Rayleigh damping of the
// deformation rate too, so it relaxes to the static value once the cores stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sim_fixtures.h"

namespace filosim {
namespace {

using test::SceneRun;

struct Sample {
  double approach_um;  // δ = R_a + R_b + contact_distance − |c_b − c_a|
  double force_pn;     // Σ λ/h of the step
  double gap_um;       // audited
  int pgs_iterations;
  bool converged;
};

TEST(SphereContact, NoInterpenetrationAndASmoothlyRisingForce) {
  SceneRun run(test::validation_scene("two_spheres_contact.toml"));
  const Scene& scene = run.scene();
  const double radii = scene.cells[0].body.radii_um.x() + scene.cells[1].body.radii_um.x();
  const double cd = scene.solver.contact_distance_um;
  const long approach_steps = static_cast<long>(scene.cells[0].trajectory.waypoints.back().frame) *
                              scene.info.steps_per_frame;
  std::vector<Sample> samples;
  for (long s = 0; s < total_steps(scene); ++s) {
    const StepRecord& r = run.sim().step();
    const Frame f = run.now();
    samples.push_back({radii + cd - (f.core_centers_um[1] - f.core_centers_um[0]).norm(),
                       r.total_normal_force_pn,
                       test::surface_gap_um(run.body_surface(f, 0), run.body_surface(f, 1)),
                       r.pgs_iterations, r.pgs_converged});
  }
  double min_gap = INFINITY;
  int iterations_max = 0, unconverged = 0;
  for (const Sample& s : samples) {
    min_gap = std::min(min_gap, s.gap_um);
    iterations_max = std::max(iterations_max, s.pgs_iterations);
    unconverged += !s.converged;
  }
  // The rise while the cores approach, from the first step with a force on.
  std::size_t first = 0;
  while (first < samples.size() && !(samples[first].force_pn > 0)) ++first;
  const auto last = static_cast<std::size_t>(approach_steps) - 1;
  ASSERT_LT(first + 10, last);
  const double final_force = samples.back().force_pn;
  double largest_jump = 0.0;
  for (std::size_t i = first + 1; i <= last; ++i) {
    largest_jump = std::max(largest_jump, std::abs(samples[i].force_pn - samples[i - 1].force_pn));
  }
  // Settling is a drift of the mean; the rows' patch (each triangle's nearest partner,
  // collision/internal/nearest_pairs.h) still changes as partners switch, which makes the force
  // jitter while the mean stays (measured: a range of 3.1 % of the force over the last 20 steps,
  // the mean drifting by 0.05 %).
  const auto mean_force = [&](std::size_t from, std::size_t to) {
    double sum = 0;
    for (std::size_t i = from; i < to; ++i) sum += samples[i].force_pn;
    return sum / static_cast<double>(to - from);
  };
  const std::size_t n = samples.size();
  const double settled_change = std::abs(mean_force(n - 10, n) - mean_force(n - 20, n - 10));
  double held_low = INFINITY, held_high = 0;
  for (std::size_t i = n - 20; i < n; ++i) {
    held_low = std::min(held_low, samples[i].force_pn);
    held_high = std::max(held_high, samples[i].force_pn);
  }
  for (std::size_t i = 9; i < samples.size(); i += 10) {
    std::printf("step %3zu  delta %.4f um  force %8.1f pN  audited gap %.5f um  pgs %d\n", i + 1,
                samples[i].approach_um, samples[i].force_pn, samples[i].gap_um,
                samples[i].pgs_iterations);
  }
  std::printf(
      "min audited gap %.5f um; first force at step %zu; force at the end of the approach "
      "%.1f pN (delta %.3f um), settled %.1f pN (mean of the last 10 steps against the 10 "
      "before: %.2f pN; range over the last 20: %.1f pN); largest "
      "step-to-step change while approaching %.1f pN; PGS sweeps max %d, unconverged %d\n",
      min_gap, first + 1, samples[last].force_pn, samples[last].approach_um, final_force,
      settled_change, held_high - held_low, largest_jump, iterations_max, unconverged);
  EXPECT_GE(min_gap, 0.0);
  EXPECT_EQ(unconverged, 0);
  // Rising: from the first touch to the end of the approach by far more than any one step's
  // change, which stays within 15 % of the final force (rows appear and go as the patch grows,
  // and with overdamped bodies the force follows each new patch node at once: 170 pN at most
  // here, where the whole mass floor's inertia smoothed it to 124 pN and then rang).
  EXPECT_GT(samples[last].force_pn, 3.0 * samples[first + 10].force_pn);
  EXPECT_LT(largest_jump, 0.15 * final_force);
  // Held: the force settles (the damping of the approach is gone) and stays, within 1 % over
  // the last 20 steps (1.5 pN here; 35 pN with the whole floor, whose bodies rang).
  EXPECT_LT(settled_change, 0.01 * final_force);
  EXPECT_LT(held_high - held_low, 0.01 * final_force);
  EXPECT_LT(final_force, samples[last].force_pn);
}

}  // namespace
}  // namespace filosim
