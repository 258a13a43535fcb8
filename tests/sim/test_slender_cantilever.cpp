// A slender filopodium bent by a constant tip force settles as at cell scale
// (scenes/validation/slender_cantilever.toml): overdamped, it reaches the large-deflection
// elastica within 0.5 % of L within 1 s of simulated time and overshoots its final deflection
// by less than 1 %, at PL²/EI = 0.5 and 5. The same scene with the mass floor kept whole and no
// medium (the dynamics before the floor was lowered) is still far from the elastica after 1 s,
// on its way to swinging about it: what these checks catch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "sim_fixtures.h"
#include "support/elastica.h"

namespace filosim {
namespace {

struct Settling {
  std::vector<double> deflection_um;  // tip, across the root's axis, per step
  double elastica_um = 0;
  double length_um = 0;
  double pgs_mean = 0;
  int unconverged = 0;
};

Settling settle(double alpha, double min_damping_ratio, double viscosity_pa_s) {
  Scene scene = test::validation_scene("slender_cantilever.toml");
  scene.solver.filopodium_min_damping_ratio = min_damping_ratio;
  scene.medium.viscosity_pa_s = viscosity_pa_s;
  ExplicitFilopodiumSpec& spec = scene.cells.at(0).explicit_filopodia.at(0);
  const double r = spec.radius_um;
  const double bending =
      scene.material("filopodium").young_pa * std::numbers::pi * r * r * r * r / 4;
  const double force = alpha * bending / (spec.length_um * spec.length_um);
  spec.tip_force.magnitude_pn = {force, force};
  test::SceneRun run(std::move(scene));
  const FilopodiumGeometry& fil = run.geometry().filopodia.at(0);
  const Mat3X rest = test::in_root_frame(fil.rest_positions, fil.rest_rotations[0]);
  const Eigen::Index tip = rest.cols() - 1;
  Settling out;
  out.length_um = rest(0, tip);  // the chain is straight along the root's axis
  out.elastica_um = out.length_um * test::elastica_tip(alpha).y();
  const long steps = total_steps(run.scene());
  for (long s = 0; s < steps; ++s) {
    const StepRecord& record = run.sim().step();
    out.pgs_mean += static_cast<double>(record.pgs_iterations) / static_cast<double>(steps);
    out.unconverged += !record.pgs_converged;
    const Frame f = run.now();
    const Mat3X local =
        test::in_root_frame(f.filopodium_positions[0], f.filopodium_rotations[0][0]);
    out.deflection_um.push_back((local.col(tip) - rest.col(tip)).tail<2>().norm());
  }
  return out;
}

// Largest |w − elastica| from 1 s on, and the overshoot of the peak over the final deflection,
// both as fractions of L.
struct Measures {
  double late_error = 0;
  double overshoot = 0;
};

Measures measure(const Settling& s, double h) {
  const std::vector<double>& w = s.deflection_um;
  const auto one_second = static_cast<std::size_t>(std::lround(1.0 / h)) - 1;
  Measures m;
  for (std::size_t i = one_second; i < w.size(); ++i)
    m.late_error = std::max(m.late_error, std::abs(w[i] - s.elastica_um) / s.length_um);
  m.overshoot = (*std::max_element(w.begin(), w.end()) - w.back()) / w.back();
  std::printf("  deflection / L every 0.25 s:");
  for (std::size_t i = 24; i < w.size(); i += 25) std::printf(" %.4f", w[i] / s.length_um);
  std::printf("\n");
  return m;
}

TEST(SlenderCantilever, ReachesTheElasticaWithinASecondWithoutOvershoot) {
  const double h = test::validation_scene("slender_cantilever.toml").info.time_step_s;
  for (const double alpha : {0.5, 5.0}) {
    const Settling s = settle(alpha, 2.0, 1e-3);
    const Measures m = measure(s, h);
    std::printf(
        "PL^2/EI = %.1f: elastica %.4f L, final %.4f L; from 1 s within %.4f L of the elastica; "
        "overshoot %.3f %%; PGS sweeps mean %.2f, unconverged %d\n",
        alpha, s.elastica_um / s.length_um, s.deflection_um.back() / s.length_um, m.late_error,
        100 * m.overshoot, s.pgs_mean, s.unconverged);
    EXPECT_LT(m.late_error, 0.005) << alpha;
    EXPECT_LT(m.overshoot, 0.01) << alpha;
    EXPECT_EQ(s.unconverged, 0) << alpha;
  }
}

TEST(SlenderCantilever, WithTheWholeFloorAndNoMediumItSwings) {
  const double h = test::validation_scene("slender_cantilever.toml").info.time_step_s;
  const Settling s = settle(0.5, 0.0, 0.0);
  const Measures m = measure(s, h);
  std::printf("whole floor, no medium: from 1 s within %.4f L of the elastica, overshoot %.1f %%\n",
              m.late_error, 100 * m.overshoot);
  EXPECT_GT(m.late_error, 0.01);  // still far from it after 1 s (it swings with a period of ~10 s)
}

}  // namespace
}  // namespace filosim
