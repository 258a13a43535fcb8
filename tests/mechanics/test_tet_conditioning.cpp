// The conditioning of a cell body's system A = M + hD + h²K over its free nodes, for the paper's
// material and time step (docs/architecture.md, "Scale warning"): with the core prescribed and the
// mass floor on it must stay below 1e8. λ_max is bounded from above (Gershgorin) and λ_min
// estimated by inverse iteration with the body's own factorisation, so the estimate errs high.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <iostream>

#include "common/random.h"
#include "mechanics/tet_body.h"
#include "mechanics/tet_core.h"
#include "tet_test_materials.h"
#include "tet_test_meshes.h"

namespace filosim {
namespace {

struct ConditionEstimate {
  double largest_bound;  // >= λ_max
  double smallest;       // Rayleigh quotient of inverse iteration, -> λ_min from above
  double condition() const { return largest_bound / smallest; }
};

Eigen::SparseMatrix<double> full_symmetric(const SparseUpper& upper) {
  const Eigen::SparseMatrix<double> lower = upper.transpose();
  Eigen::SparseMatrix<double> a = upper + lower;
  a.diagonal() = upper.diagonal();
  return a;
}

ConditionEstimate estimate_condition(const TetBody& body, int iterations = 300) {
  const Eigen::SparseMatrix<double> a = full_symmetric(body.system_matrix());
  ConditionEstimate e{0.0, 0.0};
  for (Eigen::Index j = 0; j < a.outerSize(); ++j) {  // symmetric: column sums = row sums
    double sum = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, j); it; ++it) sum += std::abs(it.value());
    e.largest_bound = std::max(e.largest_bound, sum);
  }
  RandomStream random = RandomStream(4).child("inverse_iteration");
  VecX x(a.rows());
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = random.normal();
  x.normalize();
  for (int k = 0; k < iterations; ++k) {
    x = body.factorization().solve(x);
    x.normalize();
  }
  e.smallest = x.dot(a * x);
  return e;
}

TetBody paper_body(const TetMesh& mesh, double core_radius_um, double mass_ratio) {
  const std::vector<Eigen::Index> core =
      core_radius_um > 0 ? select_core_nodes(mesh, core_radius_um) : std::vector<Eigen::Index>{};
  TetBody body(mesh, test::paper_body_material(), {test::kPaperTimeStep, mass_ratio, core});
  EXPECT_EQ(body.free_motion(), StepStatus::ok);
  return body;
}

TEST(TetConditioning, EstimatorBracketsTheDenseSpectrum) {
  const TetMesh mesh = test::ball_mesh(3, 3.0);
  const TetBody body = paper_body(mesh, 0.9, test::kPaperMassRatio);
  const Eigen::SelfAdjointEigenSolver<MatX> eig(MatX(full_symmetric(body.system_matrix())));
  const ConditionEstimate e = estimate_condition(body);
  EXPECT_GE(e.largest_bound, eig.eigenvalues().maxCoeff());
  EXPECT_NEAR(e.smallest, eig.eigenvalues().minCoeff(), 1e-6 * eig.eigenvalues().minCoeff());
  const double exact = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
  EXPECT_LT(e.condition(), 3 * exact);  // Gershgorin is not far off for a stiffness matrix
  std::cout << "dense condition " << exact << ", estimate " << e.condition() << "\n";
}

TEST(TetConditioning, PaperMaterialWithCoreStaysBelow1e8) {
  // Cell-sized bodies with the default 1 µm mesh and core radius 0.3 × the smallest semi-axis.
  const TetMesh ball = test::ball_mesh(6, 6.0);
  const TetMesh ellipsoid = test::ellipsoid_mesh(6, Vec3(7.0, 5.5, 4.0));
  for (const auto& [name, mesh, core] : {std::tuple{"ball r = 6 um", &ball, 1.8},
                                         std::tuple{"ellipsoid 7 x 5.5 x 4 um", &ellipsoid, 1.2}}) {
    const TetBody body = paper_body(*mesh, core, test::kPaperMassRatio);
    const ConditionEstimate e = estimate_condition(body);
    EXPECT_LT(e.condition(), 1e8) << name;
    std::cout << name << ": " << mesh->node_count() << " nodes, " << body.core_nodes().size()
              << " core, " << body.mass_floored_nodes()
              << " masses floored, condition <= " << e.condition() << "\n";
  }
}

// Without core and floor the rigid modes are held by the physical mass alone: the estimator
// sees the 1e12-scale condition the design removes.
TEST(TetConditioning, WithoutCoreAndFloorTheRigidModesBlowItUp) {
  const TetMesh mesh = test::ball_mesh(6, 6.0);
  const ConditionEstimate e = estimate_condition(paper_body(mesh, 0.0, 0.0));
  EXPECT_GT(e.condition(), 1e8);
  std::cout << "no core, no floor: condition ~ " << e.condition() << "\n";
}

}  // namespace
}  // namespace filosim
