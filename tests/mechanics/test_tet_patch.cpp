// Patch tests: an affine displacement imposed on the boundary of an irregular mesh must give
// the same deformation gradient, hence the same strain, in every element (to 1e-10).
//  - linear: the rest stiffness K solved for the interior nodes (with the boundary as core);
//  - corotational: a large stretch, shear and rotation held by prescribed boundary nodes, the
//    interior relaxed by the body's implicit steps from a perturbed start.
#include <gtest/gtest.h>

#include <iostream>

#include "common/random.h"
#include "mechanics/tet_body.h"
#include "tet_test_elements.h"
#include "tet_test_materials.h"
#include "tet_test_meshes.h"
#include "tet_test_static.h"

namespace filosim {
namespace {

// The largest deviation of any element's deformation gradient from `expected`.
double worst_gradient_error(const TetMesh& mesh, const Mat3X& x, const Mat3& expected) {
  double worst = 0.0;
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    Mat34 rest, now;
    for (int a = 0; a < 4; ++a) {
      rest.col(a) = mesh.rest_positions.col(mesh.tets(a, e));
      now.col(a) = x.col(mesh.tets(a, e));
    }
    const Mat3 f = tet_deformation_gradient(tet_rest_data(rest), now);
    worst = std::max(worst, (f - expected).cwiseAbs().maxCoeff());
  }
  return worst;
}

std::vector<TetMesh> irregular_meshes() {
  RandomStream random = RandomStream(4).child("patch_meshes");
  TetMesh box = test::box_mesh(3, 4, 3, Vec3(3.0, 4.0, 3.0));
  test::jitter_interior(box, 1.0, 0.15, random);
  TetMesh ball = test::ball_mesh(3, 3.0);
  test::jitter_interior(ball, 1.0, 0.08, random);
  return {box, ball};
}

TEST(TetPatch, LinearDisplacementGivesUniformStrain) {
  RandomStream random = RandomStream(4).child("patch_linear");
  for (const TetMesh& mesh : irregular_meshes()) {
    Mat3 g;
    for (Eigen::Index i = 0; i < 9; ++i) g.data()[i] = random.uniform(-0.3, 0.3);
    const Vec3 c(0.1, -0.2, 0.3);
    const std::vector<Eigen::Index> boundary = test::boundary_nodes(mesh);
    const TetBody body(mesh, test::paper_body_material(), {test::kPaperTimeStep, 0.0, boundary});
    VecX imposed(3 * mesh.node_count());
    for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
      imposed.segment<3>(3 * i) = g * mesh.rest_positions.col(i) + c;
    }
    const VecX u = test::solve_linear_static(body, imposed, VecX::Zero(imposed.size()));
    const Mat3X x = mesh.rest_positions + Eigen::Map<const Mat3X>(u.data(), 3, mesh.node_count());
    const double error = worst_gradient_error(mesh, x, Mat3::Identity() + g);
    EXPECT_LT(error, 1e-10);
    std::cout << mesh.node_count() << " nodes: worst |grad u - G| = " << error << "\n";
  }
}

TEST(TetPatch, LargeAffineDeformationIsTheCorotationalEquilibrium) {
  RandomStream random = RandomStream(4).child("patch_corotational");
  const Mat3 stretch_shear = (Mat3() << 1.3, 0.2, 0.0, 0.0, 0.9, 0.1, 0.0, 0.0, 1.1).finished();
  const Mat3 f =
      Eigen::AngleAxisd(1.0, Vec3(1, -1, 2).normalized()).toRotationMatrix() * stretch_shear;
  const Vec3 t(2.0, -1.0, 0.5);
  for (const TetMesh& mesh : irregular_meshes()) {
    const std::vector<Eigen::Index> boundary = test::boundary_nodes(mesh);
    TetBody body(mesh, test::paper_body_material(),
                 {test::kPaperTimeStep, test::kPaperMassRatio, boundary});
    Mat3X targets(3, static_cast<Eigen::Index>(boundary.size()));
    for (size_t b = 0; b < boundary.size(); ++b) {
      targets.col(static_cast<Eigen::Index>(b)) = f * mesh.rest_positions.col(boundary[b]) + t;
    }
    body.set_core_target_positions(targets);
    Mat3X start = (f * mesh.rest_positions).colwise() + t;
    for (Eigen::Index i = 0; i < start.size(); ++i) start.data()[i] += 0.1 * random.uniform(-1, 1);
    body.set_positions(start);
    for (int s = 0; s < 400; ++s) ASSERT_EQ(body.free_motion(), StepStatus::ok);
    const double error = worst_gradient_error(mesh, body.positions(), f);
    EXPECT_LT(error, 1e-10);
    std::cout << mesh.node_count() << " nodes: worst |F - F_imposed| = " << error << "\n";
  }
}

}  // namespace
}  // namespace filosim
