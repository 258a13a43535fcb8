// A driven core follows its trajectory exactly (scenes/validation/core_trajectory.toml): every
// core node is displaced by the trajectory's displacement after every step, under a tip force
// and a wall contact, and Frame::core_centers_um is that point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "sim_fixtures.h"

namespace filosim {
namespace {

// The path of docs/scene-format.md written out here: piecewise linear in frame time through
// (0, start) and the waypoints, constant after the last.
Vec3 expected_centre(const Vec3& start, const std::vector<Waypoint>& waypoints, double t) {
  double t0 = 0.0;
  Vec3 p0 = start;
  for (const Waypoint& w : waypoints) {
    if (t <= w.frame) {
      const double a = (t - t0) / (w.frame - t0);
      return p0 + a * (w.position_um - p0);
    }
    t0 = w.frame;
    p0 = w.position_um;
  }
  return p0;
}

TEST(CoreTrajectory, EveryCoreNodeMovesExactlyWithTheTrajectory) {
  test::SceneRun run(test::validation_scene("core_trajectory.toml"));
  const Scene& scene = run.scene();
  const CellSpec& cell = scene.cells[0];
  const CellGeometry& body = run.geometry().cells[0];
  ASSERT_LT((body.rest_centroid_um - cell.body.center_um).norm(), 1e-9);
  const auto& core = run.sim().core_nodes(0);
  ASSERT_GE(core.size(), 4u);
  double worst = 0.0, worst_centre = 0.0;
  int contact_steps = 0;
  for (long s = 1; s <= total_steps(scene); ++s) {
    const StepRecord& r = run.sim().step();
    contact_steps += r.contact_rows > 0;
    const Vec3 centre = expected_centre(cell.body.center_um, cell.trajectory.waypoints,
                                        static_cast<double>(s) / scene.info.steps_per_frame);
    const Frame f = run.now();
    for (Eigen::Index n : core) {
      const Vec3 moved = f.body_positions[0].col(n) - body.mesh.rest_positions.col(n);
      worst = std::max(worst, (moved - (centre - body.rest_centroid_um)).norm());
    }
    worst_centre = std::max(worst_centre, (f.core_centers_um[0] - centre).norm());
  }
  std::printf(
      "core nodes %zu, steps with wall contact %d, worst core node miss %.3e um, "
      "worst reported centre miss %.3e um\n",
      core.size(), contact_steps, worst, worst_centre);
  EXPECT_GT(contact_steps, 5);  // the body was pushed into the floor while it moved
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_centre, 1e-12);
}

}  // namespace
}  // namespace filosim
