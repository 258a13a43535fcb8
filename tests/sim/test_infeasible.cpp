// A body whose driven core reaches its own surface, driven into a wall
// (scenes/validation/core_against_wall.toml): while it is clear of the wall the steps are
// feasible; once its target lies closer than the contact distance, every step is reported
// infeasible, naming the cell, quickly, and the run goes on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "sim_fixtures.h"

namespace filosim {
namespace {

TEST(Infeasible, ABodyDrivenIntoAWallIsReportedNamingTheCell) {
  test::SceneRun run(test::validation_scene("core_against_wall.toml"));
  const Scene& scene = run.scene();
  const double cd = scene.solver.contact_distance_um;
  int feasible_clear = 0, infeasible_pressed = 0, pressed = 0, iterations_max = 0;
  std::string names;
  for (long s = 0; s < total_steps(scene); ++s) {
    const StepRecord& r = run.sim().step();
    const Frame f = run.now();
    double front = INFINITY;
    for (int n : run.geometry().cells[0].surface.nodes) {
      front = std::min(front, f.body_positions[0](0, n));
    }
    // The plane is x = 0; the body's front should be kept at cd from it.
    if (front > cd + 1e-9) {
      feasible_clear += !r.infeasible;
    } else {
      ++pressed;
      infeasible_pressed += r.infeasible;
      iterations_max = std::max(iterations_max, r.pgs_iterations);
      if (r.infeasible) names = r.infeasible_cells;
      EXPECT_NE(r.infeasible_cells.find("pressed"), std::string::npos) << r.step;
    }
  }
  std::printf(
      "steps clear of the wall %d (feasible %d), pressed %d (reported infeasible %d, "
      "naming \"%s\", PGS sweeps at most %d); totals: %ld infeasible of %ld steps\n",
      total_steps(scene) > 0 ? static_cast<int>(total_steps(scene)) - pressed : 0, feasible_clear,
      pressed, infeasible_pressed, names.c_str(), iterations_max,
      run.sim().totals().infeasible_steps, run.sim().totals().steps);
  EXPECT_EQ(feasible_clear, static_cast<int>(total_steps(scene)) - pressed);
  EXPECT_GE(feasible_clear, 3);
  EXPECT_GE(pressed, 20);
  EXPECT_EQ(infeasible_pressed, pressed);
  EXPECT_EQ(run.sim().totals().infeasible_steps, pressed);
  EXPECT_EQ(run.sim().totals().steps, total_steps(scene));
  EXPECT_LT(iterations_max, scene.solver.max_iterations / 10);
  EXPECT_NE(names.find("cell 1"), std::string::npos);
}

}  // namespace
}  // namespace filosim
