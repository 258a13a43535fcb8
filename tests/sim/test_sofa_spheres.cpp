// SOFA's two-sphere contact scene (scenes/validation/sofa_two_spheres.toml), the benchmark
// anchor of docs/performance.md: in both compliance modes no interpenetration by the
// independent surface audit and every step converged; the warped mode's contact force within
// a few percent of the exact mode's. The time per step is printed, not asserted (benchmarks are
// tools/bench/sofa_spheres).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "sim_fixtures.h"

namespace filosim {
namespace {

using test::SceneRun;

struct Outcome {
  double min_gap_um = INFINITY;
  int unconverged = 0;
  double final_force_pn = 0;
  double ms_per_step = 0;
  long dofs = 0;
};

Outcome run_in(ComplianceMode mode) {
  Scene scene = test::validation_scene("sofa_two_spheres.toml");
  scene.solver.compliance = mode;
  SceneRun run(scene);
  Outcome out;
  for (const CellGeometry& cell : run.geometry().cells) out.dofs += 3 * cell.mesh.node_count();
  double seconds = 0;
  for (long s = 0; s < total_steps(scene); ++s) {
    const auto start = std::chrono::steady_clock::now();
    const StepRecord& r = run.sim().step();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.unconverged += !r.pgs_converged;
    out.final_force_pn = r.total_normal_force_pn;
    const Frame f = run.now();
    out.min_gap_um = std::min(out.min_gap_um,
                              test::surface_gap_um(run.body_surface(f, 0), run.body_surface(f, 1)));
  }
  out.ms_per_step = 1e3 * seconds / static_cast<double>(total_steps(scene));
  std::printf(
      "%s: %ld DoFs, min audited gap %.5f um, final force %.1f pN, unconverged %d, "
      "%.1f ms per step (audit excluded)\n",
      mode == ComplianceMode::exact ? "exact" : "warped", out.dofs, out.min_gap_um,
      out.final_force_pn, out.unconverged, out.ms_per_step);
  return out;
}

TEST(SofaSpheres, BothModesHoldTheContactAndAgreeOnItsForce) {
  const Outcome exact = run_in(ComplianceMode::exact);
  const Outcome warped = run_in(ComplianceMode::warped);
  EXPECT_GT(exact.dofs, 7200);  // the anchor's 7,515 DoFs, within the mesher's tolerance
  EXPECT_LT(exact.dofs, 7800);
  for (const Outcome* o : {&exact, &warped}) {
    EXPECT_GE(o->min_gap_um, -0.02);
    EXPECT_EQ(o->unconverged, 0);
    EXPECT_GT(o->final_force_pn, 0.0);
  }
  EXPECT_NEAR(warped.final_force_pn, exact.final_force_pn, 0.05 * exact.final_force_pn);
}

}  // namespace
}  // namespace filosim
