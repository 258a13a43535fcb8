// Steps that no forces can solve (issue 7: "an infeasible step (cores driven into each other, a
// filopodium trapped) is detected and reported naming the cells"). In each scene the parts of
// the surfaces that meet are kinematic (driven core nodes), so once their targets leave less
// room than the contact distance asks for, every step must be flagged infeasible, naming the
// cells, quickly (a certificate, not max_iterations), and the run must go on; before that every
// step must be feasible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <string>

#include "common/error.h"
#include "sim_fixtures.h"

namespace filosim {
namespace {

// Runs the scene to its end. `room` is how much more the kinematic geometry of a frame allows
// than the contact distances need [µm]: > 0 means a solution exists.
void expect_infeasible_once_out_of_room(
    const char* file, const std::function<double(const test::SceneRun&, const Frame&)>& room,
    std::initializer_list<const char*> named, int min_clear, int min_pressed) {
  test::SceneRun run(test::validation_scene(file));
  const Scene& scene = run.scene();
  int clear = 0, feasible_clear = 0, pressed = 0, infeasible_pressed = 0, iterations_max = 0;
  std::string names;
  for (long s = 0; s < total_steps(scene); ++s) {
    const StepRecord& r = run.sim().step();
    if (room(run, run.now()) > 1e-9) {
      ++clear;
      feasible_clear += !r.infeasible;
      continue;
    }
    ++pressed;
    infeasible_pressed += r.infeasible;
    iterations_max = std::max(iterations_max, r.pgs_iterations);
    if (r.infeasible) names = r.infeasible_cells;
    for (const char* cell : named) {
      EXPECT_NE(r.infeasible_cells.find(cell), std::string::npos) << r.step << ' ' << cell;
    }
  }
  std::printf(
      "%s: steps with room %d (feasible %d), without %d (reported infeasible %d, naming \"%s\", "
      "PGS sweeps at most %d); totals: %ld infeasible of %ld steps\n",
      file, clear, feasible_clear, pressed, infeasible_pressed, names.c_str(), iterations_max,
      run.sim().totals().infeasible_steps, run.sim().totals().steps);
  EXPECT_EQ(feasible_clear, clear);
  EXPECT_GE(clear, min_clear);
  EXPECT_GE(pressed, min_pressed);
  EXPECT_EQ(infeasible_pressed, pressed);
  EXPECT_EQ(run.sim().totals().infeasible_steps, pressed);
  EXPECT_EQ(run.sim().totals().steps, total_steps(scene));
  EXPECT_LT(iterations_max, scene.solver.max_iterations / 10);
}

// The extreme coordinate `axis` of cell `cell`'s surface nodes in frame f: largest if `top`.
double surface_extreme(const test::SceneRun& run, const Frame& f, int cell, int axis, bool top) {
  double out = top ? -INFINITY : INFINITY;
  for (int n : run.geometry().cells[static_cast<std::size_t>(cell)].surface.nodes) {
    const double v = f.body_positions[static_cast<std::size_t>(cell)](axis, n);
    out = top ? std::max(out, v) : std::min(out, v);
  }
  return out;
}

TEST(Infeasible, ABodyDrivenIntoAWallIsReportedNamingTheCell) {
  // The plane is x = 0; the body's front should be kept at cd from it.
  expect_infeasible_once_out_of_room(
      "core_against_wall.toml",
      [](const test::SceneRun& run, const Frame& f) {
        return surface_extreme(run, f, 0, 0, false) - run.scene().solver.contact_distance_um;
      },
      {"cell 1", "pressed"}, 3, 20);
}

TEST(Infeasible, CoresDrivenIntoEachOtherAreReportedNamingBothCells) {
  expect_infeasible_once_out_of_room(
      "cores_into_each_other.toml",
      [](const test::SceneRun& run, const Frame& f) {
        return test::surface_gap_um(run.body_surface(f, 0), run.body_surface(f, 1)) -
               run.scene().solver.contact_distance_um;
      },
      {"cell 1", "cell 2", "left", "right"}, 3, 20);
}

TEST(Infeasible, WithOnInfeasibleStopTheFirstSuchStepEndsTheRunNamingTheCells) {
  Scene scene = test::validation_scene("cores_into_each_other.toml");
  scene.solver.on_infeasible = InfeasiblePolicy::stop;
  test::SceneRun run(std::move(scene));
  long steps = 0;
  try {
    for (; steps < total_steps(run.scene()); ++steps) run.sim().step();
    ADD_FAILURE() << "no step stopped the run";
  } catch (const NumericalError& e) {
    const std::string message = e.what();
    std::printf("stopped after %ld steps: %s\n", steps, message.c_str());
    EXPECT_NE(message.find("cell 1"), std::string::npos) << message;
    EXPECT_NE(message.find("cell 2"), std::string::npos) << message;
    EXPECT_NE(message.find("on_infeasible"), std::string::npos) << message;
    EXPECT_GE(steps, 3);  // the steps with room ran
  }
}

}  // namespace
}  // namespace filosim
