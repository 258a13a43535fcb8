// The numerical mass floor against a filopodium's response to a tip force
// (scenes/validation/mass_floor_filopodium.toml), heavy: a study for the defaults of
// solver.min_mass_ratio, the damping ratio targets and [medium]. Prints, per setting, the
// overshoot of the tip deflection over its settled value, the 2 % settling time and the PGS
// sweeps; checks that the floor changes only the way there, not the settled state, and that
// with the floor lowered until the slowest mode is overdamped there is no overshoot.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sim_fixtures.h"

namespace filosim {
namespace {

struct Response {
  std::vector<double> deflection_um;  // tip, lateral, in the root's frame, per step
  double iterations_mean = 0;
  int iterations_max = 0;
  int unconverged = 0;
  double seconds = 0;
};

struct Setting {
  const char* name;
  double min_mass_ratio, min_damping_ratio, viscosity_pa_s;
};

Response respond(const Setting& setting) {
  Scene scene = test::validation_scene("mass_floor_filopodium.toml");
  scene.solver.min_mass_ratio = setting.min_mass_ratio;
  scene.solver.min_damping_ratio = setting.min_damping_ratio;
  scene.solver.filopodium_min_damping_ratio = setting.min_damping_ratio;
  scene.medium.viscosity_pa_s = setting.viscosity_pa_s;
  test::SceneRun run(std::move(scene));
  const FilopodiumGeometry& fil = run.geometry().filopodia.at(0);
  const Mat3X rest = test::in_root_frame(fil.rest_positions, fil.rest_rotations[0]);
  const Eigen::Index tip = rest.cols() - 1;
  Response out;
  const auto start = std::chrono::steady_clock::now();
  const long steps = total_steps(run.scene());
  for (long s = 0; s < steps; ++s) {
    const StepRecord& r = run.sim().step();
    out.iterations_mean += static_cast<double>(r.pgs_iterations) / steps;
    out.iterations_max = std::max(out.iterations_max, r.pgs_iterations);
    out.unconverged += !r.pgs_converged;
    const Frame f = run.now();
    const Mat3X local =
        test::in_root_frame(f.filopodium_positions[0], f.filopodium_rotations[0][0]);
    out.deflection_um.push_back((local.col(tip) - rest.col(tip)).tail<2>().norm());
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

TEST(MassFloor, ChangesTheWayToTheSettledTipDeflectionNotTheDeflection) {
  const double h = test::validation_scene("mass_floor_filopodium.toml").info.time_step_s;
  std::vector<double> settled;
  const Setting settings[] = {{"floor whole, no medium (before)", 1e-2, 0.0, 0.0},
                              {"floor whole 1e-3, no medium", 1e-3, 0.0, 0.0},
                              {"floor whole 1e-4, no medium", 1e-4, 0.0, 0.0},
                              {"floor lowered to damping ratio 2, water", 1e-2, 2.0, 1e-3}};
  for (const Setting& setting : settings) {
    const Response r = respond(setting);
    const std::vector<double>& w = r.deflection_um;
    const double final = w.back();
    const double peak = *std::max_element(w.begin(), w.end());
    std::size_t settle = w.size();  // first step from which |w − final| stays within 2 %
    while (settle > 0 && std::abs(w[settle - 1] - final) <= 0.02 * final) --settle;
    std::size_t rise = 0;  // first step at 90 % of the settled deflection
    while (rise < w.size() && w[rise] < 0.9 * final) ++rise;
    const double overshoot = (peak - final) / final;
    std::printf(
        "%s: settled tip deflection %.4f um, peak %.4f um (overshoot %.1f %%), 90 %% at %.2f s, "
        "within 2 %% from %.2f s; PGS sweeps mean %.1f, max %d, unconverged %d; %.1f s\n",
        setting.name, final, peak, 100.0 * overshoot, h * (rise + 1),
        h * static_cast<double>(settle + 1), r.iterations_mean, r.iterations_max, r.unconverged,
        r.seconds);
    std::printf("  deflection every 0.05 s:");
    for (std::size_t i = 4; i < w.size(); i += 5) std::printf(" %.3f", w[i]);
    std::printf("\n");
    EXPECT_EQ(r.unconverged, 0) << setting.name;
    EXPECT_LT(std::abs(w.back() - w[w.size() - 21]), 1e-3 * final)
        << "not settled: " << setting.name;
    if (setting.min_damping_ratio > 0) {
      EXPECT_LT(overshoot, 0.01) << setting.name;
    }
    settled.push_back(final);
  }
  for (double s : settled) EXPECT_NEAR(s, settled.back(), 0.01 * settled.back());
}

}  // namespace
}  // namespace filosim
