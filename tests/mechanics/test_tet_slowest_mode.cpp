// A body's slowest mode with its core held (tet_slowest_mode.h): subspace iteration against a
// dense generalised eigensolver, and the mass floor lowered until that mode is overdamped.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cstdio>

#include "mechanics/tet_body.h"
#include "mechanics/tet_core.h"
#include "tet_test_materials.h"
#include "tet_test_meshes.h"

namespace filosim {
namespace {

TetBody paper_ball(double min_damping_ratio) {
  TetMesh mesh = test::ball_mesh(3, 4.0);
  TetBodySettings settings;
  settings.time_step_s = test::kPaperTimeStep;
  settings.min_mass_ratio = test::kPaperMassRatio;
  settings.min_damping_ratio = min_damping_ratio;
  settings.core_nodes = select_core_nodes(mesh, 1.0);
  return TetBody(std::move(mesh), test::paper_body_material(), settings);
}

// λ₁ of K φ = λ M φ over the free DoFs, dense.
double dense_lowest_eigenvalue(const TetBody& body) {
  const MatX k_full = MatX(body.stiffness_matrix());
  const Eigen::Index n = body.dof_count();
  MatX k(n, n);
  VecX m(n);
  std::vector<Eigen::Index> full_of(static_cast<std::size_t>(n));
  for (Eigen::Index node = 0; node < body.node_count(); ++node) {
    const Eigen::Index d = body.dof_index(node);
    if (d < 0) continue;
    for (int a = 0; a < 3; ++a) {
      full_of[static_cast<std::size_t>(d + a)] = 3 * node + a;
      m[d + a] = body.nodal_masses()[node];
    }
  }
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      k(i, j) = k_full(full_of[static_cast<std::size_t>(i)], full_of[static_cast<std::size_t>(j)]);
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatX> eig(k, MatX(m.asDiagonal()),
                                                           Eigen::EigenvaluesOnly);
  return eig.eigenvalues()[0];
}

TEST(TetSlowestMode, IsTheLowestEigenpairAndTheFloorIsLoweredToOverdampIt) {
  const TetBody whole = paper_ball(0.0);
  const TetBody lowered = paper_ball(2.0);
  ASSERT_TRUE(whole.slowest_mode() && lowered.slowest_mode());
  for (const TetBody* body : {&whole, &lowered}) {
    const double dense = dense_lowest_eigenvalue(*body);
    EXPECT_NEAR(body->slowest_mode()->stiffness, dense, 1e-8 * dense);
  }
  std::printf("ball, core held: whole floor damping ratio %.3f (%.3g s), lowered by %.4f: %.3f\n",
              whole.slowest_mode()->damping_ratio(), whole.slowest_mode()->time_constant_s(),
              lowered.mass_floor_scale(), lowered.slowest_mode()->damping_ratio());
  EXPECT_EQ(whole.mass_floor_scale(), 1.0);
  EXPECT_LT(whole.slowest_mode()->damping_ratio(), 2.0);
  EXPECT_LT(lowered.mass_floor_scale(), 1.0);
  EXPECT_GE(lowered.slowest_mode()->damping_ratio(), 2.0);
  EXPECT_LT(lowered.slowest_mode()->damping_ratio(), 2.02);
  // One factor on every node's floor excess.
  const TetBody physical = [] {
    TetMesh mesh = test::ball_mesh(3, 4.0);
    TetBodySettings s;
    s.min_mass_ratio = 0.0;
    s.min_damping_ratio = 0.0;
    s.core_nodes = select_core_nodes(mesh, 1.0);
    return TetBody(std::move(mesh), test::paper_body_material(), s);
  }();
  for (Eigen::Index i = 0; i < whole.node_count(); i += 7) {
    const double p = physical.nodal_masses()[i];
    EXPECT_NEAR(lowered.nodal_masses()[i],
                p + lowered.mass_floor_scale() * (whole.nodal_masses()[i] - p),
                1e-12 * whole.nodal_masses()[i]);
  }
}

}  // namespace
}  // namespace filosim
