// Roots under tip forces (scenes/validation/roots_under_tip_forces.toml): each filopodium's
// first node stays on its barycentric root point, and a clamped root's frame turns with the
// body's local rotation, audited from the positions of every step.
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <algorithm>
#include <cstdio>

#include "sim_fixtures.h"

namespace filosim {
namespace {

Mat3 nearest_rotation(const Mat3& m) {
  const Eigen::JacobiSVD<Mat3> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 fix = Mat3::Identity();
  fix(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * fix * svd.matrixV().transpose();
}

// The body's rotation about a root, as the root rows define it (root_attachment.h), written out
// independently: the polar rotation of the volume-weighted mean deformation gradient
// F = D_s D_m⁻¹ of the tetrahedra sharing a node with the root's tetrahedron.
Mat3 local_rotation(const TetMesh& mesh, int root_tet, const Mat3X& x) {
  const auto corners = [&](const Mat3X& p, Eigen::Index t) {
    Mat3 d;
    for (int k = 0; k < 3; ++k) d.col(k) = p.col(mesh.tets(k + 1, t)) - p.col(mesh.tets(0, t));
    return d;
  };
  Mat3 f = Mat3::Zero();
  double volume = 0.0;
  for (Eigen::Index t = 0; t < mesh.tet_count(); ++t) {
    bool shares = false;
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) shares = shares || mesh.tets(a, t) == mesh.tets(b, root_tet);
    }
    if (!shares) continue;
    const Mat3 dm = corners(mesh.rest_positions, t);
    const double v = dm.determinant() / 6.0;
    f += v * corners(x, t) * dm.inverse();
    volume += v;
  }
  return nearest_rotation(f / volume);
}

double angle(const Quat& q) { return Eigen::AngleAxisd(q.normalized()).angle(); }

TEST(Roots, StayOnTheBodyAndAClampedFrameTurnsWithIt) {
  test::SceneRun run(test::validation_scene("roots_under_tip_forces.toml"));
  const Geometry& g = run.geometry();
  const std::size_t n = g.filopodia.size();
  ASSERT_EQ(n, 3u);
  std::vector<double> position_error(n, 0.0), frame_error(n, 0.0), body_turn(n, 0.0),
      tip_travel(n, 0.0);
  double reported = 0.0;
  for (long s = 0; s < total_steps(run.scene()); ++s) {
    reported = std::max(reported, run.sim().step().max_attachment_error_um);
    const Frame f = run.now();
    for (std::size_t i = 0; i < n; ++i) {
      const FilopodiumGeometry& fil = g.filopodia[i];
      const auto c = static_cast<std::size_t>(fil.cell - 1);
      const TetMesh& mesh = g.cells[c].mesh;
      const Mat3X& x = f.body_positions[c];
      Vec3 root = Vec3::Zero();
      for (int a = 0; a < 4; ++a) {
        root += fil.root_embedding.barycentric[a] * x.col(mesh.tets(a, fil.root_embedding.tet));
      }
      position_error[i] =
          std::max(position_error[i], (f.filopodium_positions[i].col(0) - root).norm());
      const Quat turn(local_rotation(mesh, fil.root_embedding.tet, x));
      const Quat expected = turn * fil.rest_rotations.front();
      frame_error[i] =
          std::max(frame_error[i], angle(f.filopodium_rotations[i].front() * expected.inverse()));
      body_turn[i] = std::max(body_turn[i], angle(turn));
      tip_travel[i] = std::max(
          tip_travel[i],
          (f.filopodium_positions[i].rightCols<1>() - fil.rest_positions.rightCols<1>()).norm());
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    std::printf(
        "filopodium %zu (%s): root miss %.2e um, frame vs body rotation %.2e rad, "
        "body rotation up to %.2e rad, tip travel %.3f um\n",
        i + 1, g.filopodia[i].root == RootKind::clamped ? "clamped" : "pinned", position_error[i],
        frame_error[i], body_turn[i], tip_travel[i]);
    EXPECT_LT(position_error[i], 1e-4);
  }
  std::printf("reported max attachment error %.2e um\n", reported);
  EXPECT_LT(reported, 1e-4);
  // The orientation rows are met to the solver's tolerance in rad × the filopodium radius
  // (docs/architecture.md, "Response"), and their entries are the linearised rate ½ curl v, so what
  // is left after a step is second order in the step's rotation: hold the frame to the same
  // 1e-4 um as the position, measured at the filopodium's surface.
  for (std::size_t i : {0u, 1u}) {
    EXPECT_LT(frame_error[i] * g.filopodia[i].radius_um, 1e-4) << i;
    EXPECT_GT(body_turn[i], 1e-2) << i;  // the body really turned there
  }
  EXPECT_GT(frame_error[2], 0.1);  // a pinned root's frame is free
}

}  // namespace
}  // namespace filosim
