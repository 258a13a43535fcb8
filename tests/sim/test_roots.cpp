// Roots under tip forces (scenes/validation/roots_under_tip_forces.toml): each filopodium's
// first node stays on its barycentric root point, and a clamped root's frame turns with the
// body's local rotation, audited from the positions of every step; the orientation rows'
// body entries against a finite difference of that rotation; and their violation term.
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <algorithm>
#include <cstdio>

#include "common/random.h"
#include "geometry/build_geometry.h"
#include "mechanics/compliance.h"
#include "mechanics/lcp_problem.h"
#include "mechanics/pgs.h"
#include "mechanics/rotation.h"
#include "sim/mechanical_model.h"
#include "sim/root_attachment.h"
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

// The orientation rows' entries over the body are the linearised rate of the body's local
// rotation, ω = ½ curl v of the root's neighbourhood (root_attachment.h): against the central
// difference of the independently written local_rotation() along a random velocity field,
// exactly (to the difference's accuracy) on a rigidly turned body, and to the order of the
// strain on a strained one ("small strain, any rotation").
TEST(Roots, OrientationRowsAreTheRateOfTheBodysLocalRotation) {
  const Scene scene = test::validation_scene("roots_under_tip_forces.toml");
  const Geometry g = build_geometry(scene);
  MechanicalModel model(scene, g);
  TetBody& body = model.body(0);
  const TetMesh& mesh = g.cells[0].mesh;
  RandomStream random = RandomStream(3).child("root_rows");
  const Mat3 turn = Eigen::AngleAxisd(0.7, Vec3(1, 2, -1).normalized()).toRotationMatrix();
  Mat3X strain_field(3, mesh.node_count()), v(3, mesh.node_count());
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    strain_field.data()[i] = random.normal();
    v.data()[i] = random.normal();
  }
  VecX v_free(body.dof_count());  // v over the free DoFs; the driven core does not move
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
    const Eigen::Index d = body.dof_index(i);
    if (d >= 0) {
      v_free.segment<3>(d) = v.col(i);
    } else {
      v.col(i).setZero();
    }
  }
  for (const double strain : {0.0, 2e-3}) {
    const Mat3X x = turn * (mesh.rest_positions + strain * strain_field);
    body.set_positions(x);
    int clamped = 0;
    for (std::size_t f = 0; f < g.filopodia.size(); ++f) {
      if (g.filopodia[f].root != RootKind::clamped) continue;
      ++clamped;
      const RootAttachment root(g.cells[0], g.filopodia[f], 0, 1);
      std::vector<ConstraintRow> rows;
      root.append_rows(body, model.chain(static_cast<int>(f)), 0, rows);
      ASSERT_EQ(rows.size(), 6u);
      // Row 3 + k: ω_beam,k − ω_body,k; its body entries give −ω_body,k for the velocity v.
      Vec3 predicted = Vec3::Zero();
      for (int k = 0; k < 3; ++k) {
        for (const ConstraintEntry& e : rows[static_cast<std::size_t>(3 + k)].entries) {
          if (e.component == 0) predicted[k] -= e.coefficient * v_free[e.dof];
        }
      }
      const double eps = 1e-6;
      const int tet = g.filopodia[f].root_embedding.tet;
      const Quat ahead(local_rotation(mesh, tet, x + eps * v));
      const Quat behind(local_rotation(mesh, tet, x - eps * v));
      const Vec3 measured = rotation_difference(ahead, behind) / (2 * eps);
      const double tolerance = strain == 0.0 ? 1e-6 : 2 * strain;  // measured: 5e-10, 1e-3
      EXPECT_LT((predicted - measured).norm(), tolerance * measured.norm())
          << "filopodium " << f << ", strain " << strain << ": " << predicted.transpose()
          << " against " << measured.transpose();
    }
    EXPECT_EQ(clamped, 2);
  }
}

// The orientation rows' violation term (root_attachment.cpp): a clamped root whose frame starts
// turned away from the body's local frame by θ is turned back within one step, to second order
// in θ, and without that term (the rows' free violation zeroed) the offset stays where it was.
// One step of the root's rows alone (the body and that filopodium), at rest otherwise.
TEST(Roots, AFrameTurnedOffTheBodyIsTurnedBackInOneStep) {
  const Scene scene = test::validation_scene("roots_under_tip_forces.toml");
  const Geometry g = build_geometry(scene);
  std::size_t f = 0;
  while (g.filopodia[f].root != RootKind::clamped || g.filopodia[f].cell != 1) ++f;
  const double theta = 0.01;
  for (const bool with_violation : {true, false}) {
    MechanicalModel model(scene, g);
    TetBody& body = model.body(0);
    BeamChain& chain = model.chain(static_cast<int>(f));
    // The whole filopodium turned rigidly about its first node: unstrained, its root frame off.
    const Quat turn(Eigen::AngleAxisd(theta, Vec3(1, -2, 0.5).normalized()));
    Mat3X x = chain.positions();
    std::vector<Quat> q = chain.rotations();
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      x.col(i) = x.col(0) + turn * (x.col(i) - x.col(0));
      q[static_cast<std::size_t>(i)] = turn * q[static_cast<std::size_t>(i)];
    }
    chain.set_state(x, q, Matrix6X::Zero(6, x.cols()));
    const RootAttachment root(g.cells[0], g.filopodia[f], 0, 1);
    ASSERT_NEAR(root.orientation_error_rad(body, chain), theta, 1e-12);
    ASSERT_EQ(body.free_motion(), StepStatus::ok);
    ASSERT_EQ(chain.free_motion(), StepStatus::ok);
    std::vector<ConstraintRow> rows;
    root.append_rows(body, chain, 0, rows);
    ASSERT_EQ(rows.size(), 6u);
    if (!with_violation) {
      for (std::size_t k = 3; k < 6; ++k) rows[k].free_violation = 0;
    }
    std::vector<Component*> components{&body, &chain};
    const Compliance compliance(rows, components, scene.info.time_step_s);
    const LcpProblem problem = make_lcp_problem(rows, compliance.matrix());
    PgsSettings settings;
    settings.contact_distance_um = scene.solver.contact_distance_um;
    VecX lambda = VecX::Zero(static_cast<Eigen::Index>(rows.size()));
    ASSERT_EQ(solve_pgs(problem, settings, lambda).outcome, PgsOutcome::converged);
    compliance.apply_correction(lambda, components);
    const double after = root.orientation_error_rad(body, chain);
    std::printf("frame off the body by %.3g rad, after one step %s: %.3g rad\n", theta,
                with_violation ? "with the violation term" : "without it", after);
    if (with_violation) {
      EXPECT_LT(after, theta * theta);
    } else {
      EXPECT_GT(after, 0.9 * theta);
    }
    EXPECT_LT(root.position_error_um(body, chain), 1e-6);
  }
}

}  // namespace
}  // namespace filosim
