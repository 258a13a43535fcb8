// A filopodium pushed sideways by another body (scenes/validation/filopodium_against_body.toml)
// bends around it: no penetration of its capsules into the body, and, in its root's frame, the
// shape of a cantilever with a point load where the body touches it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim_fixtures.h"

namespace filosim {
namespace {

using test::in_root_frame;

TEST(FilopodiumContact, BendsAroundTheBodyLikeAPointLoadedCantilever) {
  test::SceneRun run(test::validation_scene("filopodium_against_body.toml"));
  const FilopodiumGeometry& fil = run.geometry().filopodia.at(0);
  double min_gap = INFINITY;
  int contact_steps = 0;
  for (long s = 0; s < total_steps(run.scene()); ++s) {
    const StepRecord& r = run.sim().step();
    contact_steps += r.contact_rows > 0 && r.total_normal_force_pn > 0;
    const Frame f = run.now();
    min_gap = std::min(min_gap, test::capsule_gap_um(f.filopodium_positions[0], fil.radius_um,
                                                     run.body_surface(f, 1)));
  }
  const Frame f = run.now();
  const Mat3X local = in_root_frame(f.filopodium_positions[0], f.filopodium_rotations[0][0]);
  const Mat3X rest = in_root_frame(fil.rest_positions, fil.rest_rotations[0]);
  const Eigen::Index tip = local.cols() - 1;
  const double length = rest(0, tip);
  // The pusher's centre in the root frame: the contact is at the foot of its perpendicular.
  const Vec3 pusher = f.filopodium_rotations[0][0].inverse() *
                      (f.core_centers_um[1] - f.filopodium_positions[0].col(0));
  const double a = pusher.x();
  const Eigen::Vector2d direction = local.col(tip).tail<2>().normalized();
  const auto deflection = [&](double s) {  // lateral deflection at rest arc length s
    const auto i = std::min<Eigen::Index>(static_cast<Eigen::Index>(s / length * tip), tip - 1);
    const double t = (s - rest(0, i)) / (rest(0, i + 1) - rest(0, i));
    return direction.dot((1 - t) * local.col(i).tail<2>() + t * local.col(i + 1).tail<2>());
  };
  const double w_tip = deflection(length), w_a = deflection(a);
  const double expected = (3 * length - a) / (2 * a);
  // Turning between successive segments, before the contact and beyond it (with one segment
  // of margin for the width of the contact).
  double turn_before = 0, turn_beyond = 0;
  for (Eigen::Index i = 1; i < tip; ++i) {
    const Vec3 u = (local.col(i) - local.col(i - 1)).normalized();
    const Vec3 v = (local.col(i + 1) - local.col(i)).normalized();
    const double turn = std::atan2(u.cross(v).norm(), u.dot(v));
    if (rest(0, i) < a) turn_before += turn;
    if (rest(0, i) > a + 0.3) turn_beyond += turn;
  }
  const Vec3 tip_move = f.filopodium_positions[0].col(tip) - fil.rest_positions.col(tip);
  std::printf(
      "steps in contact %d, min capsule gap %.5f um; contact at a = %.3f um of L = %.3f "
      "um; deflection there %.4f um, at the tip %.4f um: ratio %.3f (cantilever %.3f); "
      "turning before the contact %.4f rad, beyond it %.2e rad; tip moved (%.3f, %.3f, "
      "%.3f) um\n",
      contact_steps, min_gap, a, length, w_a, w_tip, w_tip / w_a, expected, turn_before,
      turn_beyond, tip_move.x(), tip_move.y(), tip_move.z());
  EXPECT_GT(contact_steps, 50);
  EXPECT_GE(min_gap, 0.0);
  EXPECT_LT(tip_move.y(), -0.2);  // pushed aside, away from the body
  EXPECT_GT(w_a, 0.1);
  EXPECT_NEAR(w_tip / w_a, expected, 0.1 * expected);
  EXPECT_LT(turn_beyond, 0.05 * turn_before);
}

}  // namespace
}  // namespace filosim
