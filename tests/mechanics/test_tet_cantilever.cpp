// A cantilever bar of P1 tetrahedra under a tip shear load against Timoshenko's closed form
// (tet_test_cantilever.h). Linear tetrahedra are stiff in bending, so the error falls with
// refinement; the 5 % size is in the heavy suite (test_tet_cantilever_heavy.cpp).
#include <gtest/gtest.h>

#include <iostream>

#include "mechanics/tet_body.h"
#include "tet_test_cantilever.h"
#include "tet_test_materials.h"
#include "tet_test_static.h"

namespace filosim {
namespace {

using test::kBarLength;

// Errors at three sizes, 2, 4 and 8 cells across (the 5 % size is in the heavy suite).
TEST(TetCantilever, ApproachesTimoshenkoWithRefinement) {
  test::expect_cantilever_convergence({2, 4, 8}, 0.3, 0.08);
}

// The body's own implicit steps, clamped by its core and loaded at the tip, settle on the
// linear static deflection, and the core reactions balance the load and its moment.
TEST(TetCantilever, SteppedBodySettlesOnTheStaticDeflectionWithBalancedReactions) {
  const int n = 2;
  const TetMesh mesh = test::cantilever_mesh(n);
  const std::vector<Eigen::Index> clamped = test::clamped_nodes(mesh);
  Material material = test::paper_body_material();
  material.poisson = 0.3;
  // Physical (cell-scale) masses: the motion is overdamped and settles in a few hundred steps.
  // (With the floor, the slender bar's first bending mode rings at ~0.5 Hz for seconds.)
  TetBody body(mesh, material, {test::kPaperTimeStep, 0.0, clamped});
  const double load_pn = 0.01;  // small: δ/L ~ 1e-4, so the corotational answer is linear
  const VecX w = test::tip_weights(mesh);
  Mat3X forces = Mat3X::Zero(3, mesh.node_count());
  forces.row(2) = load_pn * w.transpose() / w.sum();
  body.set_external_forces(forces);
  int steps = 0;
  for (; steps < 5000; ++steps) {
    ASSERT_EQ(body.free_motion(), StepStatus::ok);
    if (body.velocities().cwiseAbs().maxCoeff() < 1e-10) break;
  }
  const VecX load = Eigen::Map<const VecX>(forces.data(), forces.size());
  const VecX u = test::solve_linear_static(body, VecX::Zero(load.size()), load);
  const Mat3X displacement = body.positions() - mesh.rest_positions;
  const double tip = u.cwiseAbs().maxCoeff();
  EXPECT_LT(
      (Eigen::Map<const VecX>(displacement.data(), displacement.size()) - u).cwiseAbs().maxCoeff(),
      1e-3 * tip);
  const Mat3X reactions = body.core_reaction_forces();
  EXPECT_LT((reactions.rowwise().sum() + forces.rowwise().sum()).norm(), 1e-10 * load_pn);
  Vec3 moment = Vec3::Zero();
  for (size_t c = 0; c < clamped.size(); ++c) {
    moment += body.positions().col(clamped[c]).cross(reactions.col(static_cast<Eigen::Index>(c)));
  }
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i)
    moment += body.positions().col(i).cross(forces.col(i));
  EXPECT_LT(moment.norm(), 1e-10 * load_pn * kBarLength);
  std::cout << "settled in " << steps << " steps; tip deflection " << tip
            << " um; force and moment residuals relative to the load "
            << (reactions.rowwise().sum() + forces.rowwise().sum()).norm() / load_pn << ", "
            << moment.norm() / (load_pn * kBarLength) << "\n";
}

}  // namespace
}  // namespace filosim
