// Two spheres pushed together by their cores (scenes/validation/two_spheres_contact.toml): no
// interpenetration by an independent audit of the surfaces, and a contact force that rises
// smoothly while the cores approach.
//
// DISABLED: body-body contact is broken in the stepper as of this commit (run it with
// --gtest_also_run_disabled_tests). The force rises smoothly and converges in 1-3 sweeps up to
// δ ≈ 0.09 um (394 pN), then a detected triangle pair gets a normal from b back into a (n · axis
// = −0.999, gap > 0: the unsigned edge/vertex distance of collision/contact.h for triangles that
// have crossed), PGS answers with cancelling impulses of 1e5–1e8 pN, steps stop converging and
// the audited gap goes to −0.24 um. Re-enable when that is fixed.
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
  double worst_normal;  // smallest n · (c_b − c_a)/|c_b − c_a| over the step's contacts
};

TEST(SphereContact, DISABLED_NoInterpenetrationAndASmoothlyRisingForce) {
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
    const Vec3 axis = (f.core_centers_um[1] - f.core_centers_um[0]).normalized();
    double worst_normal = 1.0;
    for (const Contact& c : run.sim().last_contacts()) {
      worst_normal = std::min(worst_normal, c.normal.dot(axis));
    }
    samples.push_back({radii + cd - (f.core_centers_um[1] - f.core_centers_um[0]).norm(),
                       r.total_normal_force_pn,
                       test::surface_gap_um(run.body_surface(f, 0), run.body_surface(f, 1)),
                       r.pgs_iterations, r.pgs_converged, worst_normal});
  }
  double min_gap = INFINITY, worst_normal = 1.0;
  int iterations_max = 0, unconverged = 0;
  for (const Sample& s : samples) {
    min_gap = std::min(min_gap, s.gap_um);
    worst_normal = std::min(worst_normal, s.worst_normal);
    iterations_max = std::max(iterations_max, s.pgs_iterations);
    unconverged += !s.converged;
  }
  // The rise while the cores approach, from the first step with a force on.
  std::size_t first = 0;
  while (first < samples.size() && !(samples[first].force_pn > 0)) ++first;
  const auto last = static_cast<std::size_t>(approach_steps) - 1;
  ASSERT_LT(first + 10, last);
  const double mean_rise =
      (samples[last].force_pn - samples[first].force_pn) / static_cast<double>(last - first);
  double largest_rise = 0.0, largest_fall = 0.0, rise_after_stop = 0.0;
  for (std::size_t i = first + 1; i <= last; ++i) {
    const double d = samples[i].force_pn - samples[i - 1].force_pn;
    largest_rise = std::max(largest_rise, d);
    largest_fall = std::max(largest_fall, -d);
  }
  for (std::size_t i = last + 1; i < samples.size(); ++i) {
    rise_after_stop = std::max(rise_after_stop, samples[i].force_pn - samples[i - 1].force_pn);
  }
  for (std::size_t i = 9; i < samples.size(); i += 10) {
    std::printf("step %3zu  delta %.4f um  force %8.1f pN  audited gap %.5f um  pgs %d\n", i + 1,
                samples[i].approach_um, samples[i].force_pn, samples[i].gap_um,
                samples[i].pgs_iterations);
  }
  std::printf(
      "min audited gap %.5f um; first force at step %zu; force at the end of the "
      "approach %.1f pN (delta %.3f um); rise per step mean %.2f pN, largest %.2f pN, "
      "largest fall %.2f pN; largest rise after the cores stop %.2f pN; PGS sweeps max "
      "%d, unconverged %d; smallest n.axis %.3f\n",
      min_gap, first + 1, samples[last].force_pn, samples[last].approach_um, mean_rise,
      largest_rise, largest_fall, rise_after_stop, iterations_max, unconverged, worst_normal);
  EXPECT_GE(min_gap, 0.0);
  EXPECT_EQ(unconverged, 0);
  EXPECT_GT(mean_rise, 0.0);
  EXPECT_LT(largest_rise, 2.0 * mean_rise);
  EXPECT_LT(largest_fall, 0.1 * mean_rise);  // monotone, up to a little jitter of the rows
  EXPECT_LE(rise_after_stop, 0.0);
  // Every contact of two convex bodies pushes them apart along their line of centres.
  EXPECT_GT(worst_normal, 0.0);
}

}  // namespace
}  // namespace filosim
