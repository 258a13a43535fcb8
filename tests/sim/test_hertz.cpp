// Hertz contact of two elastic spheres (scenes/validation/hertz_spheres.toml), heavy: the force
// against the approach of the driven cores follows δ^1.5 and Hertz's magnitude.
//
// What the driven core does to the comparison: Hertz's δ is the approach of points far from
// the contact in two half-spaces, and its force is set by the contact alone. Here each body is
// held by a rigid core at its centre, so the measured approach of the core centres is Hertz's
// local approach plus the elastic give of the material between the contact and the core
// surface. That give is linear in the force, F · C with C ~ 1/(E d) for a core surface at
// distance d from the contact: the further the core, the larger the bulk compliance C relative
// to the Hertz part, whose stiffness grows like √δ. A core much smaller than R lets the ball's
// bulk (the Kelvin solution about a small rigid inclusion, C ∝ 1/c) soften the response; one
// close to the contact makes the body a shell. With the core at 0.3 R (d = 0.7 R) the
// half-space estimates of the two effects nearly cancel (Boussinesq field at the core surface
// against the compliance of a rigid inclusion, both ~0.06–0.09 µm at 2.6 nN), which is why
// the scene uses the default core radius and the core-centre approach as δ; what is left is
// of order a/R ≈ 0.2 at δ/R = 0.1, within the 20 % margin.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "geometry/build_geometry.h"
#include "graded_ball.h"
#include "sim_fixtures.h"

namespace filosim {
namespace {

double hertz_force(double young, double poisson, double radius, double delta) {
  const double e_star = young / (2.0 * (1.0 - poisson * poisson));
  const double r_star = radius / 2.0;
  return 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(delta, 1.5);
}

// Measured (Release, on 2 cores shared with two other runs): exponent 1.480 over 59 steps,
// 2718 pN against Hertz's 2623 pN at δ = 0.400 um (ratio 1.036), smallest audited gap
// 0.0083 um, every step but one converged (that one stopped at the 6000 sweeps' work of its
// scene with a residual of 3.6e-7 um), patches of up to 981 rows, 274 s. What made it pass: the
// pairs found at the start of a step are kept through the free motion, in which these
// undamped, quasi-static balls spring back into each other by their whole indentation
// (collision/contact_set.h; without it the surfaces sank 0.05 um into each other by
// δ = 0.14 um), each triangle keeps only its nearest pair, measured between the points that
// face each other along the bisector of the normals (collision/contact.h,
// collision/internal/nearest_pairs.h), and the active rows are solved directly
// (mechanics/pgs_subspace.h).
TEST(Hertz, TwoSpheresFollowTheHertzLaw) {
  const auto start = std::chrono::steady_clock::now();
  Scene scene = test::validation_scene("hertz_spheres.toml");
  Geometry geometry = build_geometry(scene);
  const double radius = scene.cells[0].body.radii_um.x();
  const Vec3 ca = scene.cells[0].body.center_um, cb = scene.cells[1].body.center_um;
  const Vec3 axis = (cb - ca).normalized();
  const double alpha = 0.6;
  test::regrade_ball(geometry.cells[0], ca, radius, axis, alpha);
  test::regrade_ball(geometry.cells[1], cb, radius, -axis, alpha);
  const double contact_radius = std::sqrt(radius / 2.0 * 0.1 * radius);  // at δ = 0.1 R
  const double edge =
      test::surface_edge_length_near(geometry.cells[0], ca + radius * axis, contact_radius);
  std::printf(
      "Hertz: %ld nodes and %ld tetrahedra per body; boundary edges %.3f um within the "
      "contact radius %.3f um at delta/R = 0.1 (%.1f elements across it)\n",
      static_cast<long>(geometry.cells[0].mesh.node_count()),
      static_cast<long>(geometry.cells[0].mesh.tet_count()), edge, contact_radius,
      contact_radius / edge);
  ASSERT_GE(contact_radius / edge, 4.0);

  test::SceneRun run(std::move(scene), std::move(geometry));
  const double young = run.scene().material("body").young_pa;
  const double poisson = run.scene().material("body").poisson;
  const double cd = run.scene().solver.contact_distance_um;
  // The meshed balls are not exact spheres of radius R about their cores: the approach is
  // counted from the core distance at which their surfaces would be at contact distance,
  // |c_b − c_a|₀ − gap₀ + cd, i.e. R_a + R_b read off the mesh along the axis.
  const Frame f0 = run.now();
  const double gap0 = test::surface_gap_um(run.body_surface(f0, 0), run.body_surface(f0, 1));
  const double touch = (f0.core_centers_um[1] - f0.core_centers_um[0]).norm() - gap0 + cd;
  std::printf("initial gap %.4f um (nominal %.4f um)\n", gap0, (cb - ca).norm() - 2 * radius);
  ASSERT_GT(gap0, cd);
  std::vector<double> log_delta, log_force;
  double min_gap = INFINITY, at_tenth = 0, hertz_at_tenth = 0, delta_at_tenth = INFINITY;
  int unconverged = 0;
  double worst_unconverged_um = 0;  // the largest residual a step stopped at
  for (long s = 0; s < total_steps(run.scene()); ++s) {
    const StepRecord& r = run.sim().step();
    const Frame f = run.now();
    const double d = touch - (f.core_centers_um[1] - f.core_centers_um[0]).norm();
    const double gap = test::surface_gap_um(run.body_surface(f, 0), run.body_surface(f, 1));
    const double hertz = d > 0 ? hertz_force(young, poisson, radius, d) : 0.0;
    std::printf(
        "step %3ld delta %.4f um force %9.2f pN hertz %9.2f pN rows %4d pgs %4d%s gap "
        "%+.5f um  %.0f ms\n",
        r.step, d, r.total_normal_force_pn, hertz, r.contact_rows, r.pgs_iterations,
        r.pgs_converged ? "" : " NOT CONVERGED", gap,
        r.ms_dynamics + r.ms_detection + r.ms_response);
    std::fflush(stdout);
    min_gap = std::min(min_gap, gap);
    unconverged += !r.pgs_converged;
    if (!r.pgs_converged) worst_unconverged_um = std::max(worst_unconverged_um, r.pgs_residual_um);
    if (d >= 0.1 && d <= 0.45 && r.total_normal_force_pn > 0) {
      log_delta.push_back(std::log(d));
      log_force.push_back(std::log(r.total_normal_force_pn));
    }
    if (std::abs(d - 0.1 * radius) < std::abs(delta_at_tenth - 0.1 * radius)) {
      delta_at_tenth = d;
      at_tenth = r.total_normal_force_pn;
      hertz_at_tenth = hertz;
    }
  }
  ASSERT_GE(log_delta.size(), 5u);
  // Least-squares slope of log F against log δ.
  const auto n = static_cast<double>(log_delta.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < log_delta.size(); ++i) {
    sx += log_delta[i];
    sy += log_force[i];
    sxx += log_delta[i] * log_delta[i];
    sxy += log_delta[i] * log_force[i];
  }
  const double exponent = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "Hertz: fitted exponent %.3f over %zu steps with 0.1 <= delta <= 0.45 um; at "
      "delta %.3f um force %.1f pN, Hertz %.1f pN, ratio %.3f; min audited gap %.5f "
      "um; unconverged steps %d (largest residual %.2g um); run time %.1f s\n",
      exponent, log_delta.size(), delta_at_tenth, at_tenth, hertz_at_tenth,
      at_tenth / hertz_at_tenth, min_gap, unconverged, worst_unconverged_um, seconds);
  EXPECT_GT(exponent, 1.3);
  EXPECT_LT(exponent, 1.7);
  EXPECT_LT(std::abs(delta_at_tenth - 0.1 * radius), 0.02 * radius);
  EXPECT_NEAR(at_tenth / hertz_at_tenth, 1.0, 0.2);
  EXPECT_GE(min_gap, 0.0);
  // The solve to 1e-8 um on these ~900-row patches takes up to ~6000 sweeps' work; a step that
  // stops at the limit is counted and must have stopped close to the tolerance.
  EXPECT_LE(unconverged, 2);
  EXPECT_LT(worst_unconverged_um, 0.01 * cd);
}

}  // namespace
}  // namespace filosim
