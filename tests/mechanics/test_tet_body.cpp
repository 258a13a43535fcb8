// TetBody (mechanics/tet_body.h): assembly against element sums and finite differences, mass,
// the eliminated core, the Component interface, and determinism across thread counts.
#include <gtest/gtest.h>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#include <Eigen/Eigenvalues>
#include <limits>

#include "common/error.h"
#include "common/random.h"
#include "mechanics/tet_body.h"
#include "mechanics/tet_core.h"
#include "support/finite_difference.h"
#include "tet_test_elements.h"
#include "tet_test_materials.h"
#include "tet_test_meshes.h"

namespace filosim {
namespace {

using test::kPaperMassRatio;
using test::kPaperTimeStep;

TetBodySettings settings(std::vector<Eigen::Index> core = {}, double ratio = kPaperMassRatio) {
  return {kPaperTimeStep, ratio, std::move(core)};
}

// Positions moved by up to `amplitude` per axis, seeded.
Mat3X perturbed(const Mat3X& x, double amplitude, RandomStream& random) {
  Mat3X out = x;
  for (Eigen::Index i = 0; i < out.size(); ++i) out.data()[i] += amplitude * random.uniform(-1, 1);
  return out;
}

Mat34 element_positions(const TetMesh& mesh, const Mat3X& x, Eigen::Index e) {
  Mat34 xe;
  for (int a = 0; a < 4; ++a) xe.col(a) = x.col(mesh.tets(a, e));
  return xe;
}

MatX dense_symmetric(const SparseUpper& upper) {
  const MatX u = MatX(upper);
  return u + u.transpose() - MatX(u.diagonal().asDiagonal());
}

TEST(TetBody, MassSumsToDensityTimesVolumeWithoutTheFloor) {
  RandomStream random = RandomStream(4).child("body_mass");
  TetMesh box = test::box_mesh(3, 2, 4, Vec3(3.0, 2.0, 2.0));
  test::jitter_interior(box, 0.5, 0.3, random);
  const Material material = test::paper_body_material();
  const TetBody body(box, material, settings({}, 0.0));
  EXPECT_EQ(body.mass_floored_nodes(), 0);
  EXPECT_NEAR(body.nodal_masses().sum(), material.density_mg_per_um3 * 12.0, 1e-12 * 12e-9);
  const TetMesh ball = test::ball_mesh(3, 4.0);
  const TetBody round(ball, material, settings({}, 0.0));
  EXPECT_NEAR(round.nodal_masses().sum(), 1e-9 * test::mesh_volume(ball),
              1e-12 * 1e-9 * test::mesh_volume(ball));
}

// m_i = max(ρ V_i / 4, c h² k_i), k_i the largest diagonal entry of node i's rest stiffness,
// here summed from the element matrices.
TEST(TetBody, MassFloorRaisesToRatioTimesRestStiffnessDiagonal) {
  const TetMesh mesh = test::ball_mesh(3, 4.0);
  const LameParameters lame = lame_parameters(1e4, 0.45);
  MatX diagonal = MatX::Zero(3, mesh.node_count());
  VecX physical = VecX::Zero(mesh.node_count());
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    const TetRestData rest = tet_rest_data(element_positions(mesh, mesh.rest_positions, e));
    const Mat12 k = tet_rest_stiffness(rest, lame);
    for (int a = 0; a < 4; ++a) {
      diagonal.col(mesh.tets(a, e)) += k.diagonal().segment<3>(3 * a);
      physical[mesh.tets(a, e)] += 1e-9 * rest.volume_um3 / 4;
    }
  }
  for (const double density : {1e-9, 1e3}) {  // cell scale: all raised; heavy: none
    Material material = test::paper_body_material();
    material.density_mg_per_um3 = density;
    const TetBody body(mesh, material, settings());
    int raised = 0;
    for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
      const double floor =
          kPaperMassRatio * kPaperTimeStep * kPaperTimeStep * diagonal.col(i).maxCoeff();
      const double m = density / 1e-9 * physical[i];
      raised += m < floor ? 1 : 0;
      EXPECT_NEAR(body.nodal_masses()[i], std::max(m, floor), 1e-12 * std::max(m, floor));
    }
    EXPECT_EQ(body.mass_floored_nodes(), raised);
    EXPECT_EQ(raised, density < 1e-3 ? mesh.node_count() : 0);
  }
}

TEST(TetBody, StiffnessIsTheSumOfElementTangentsAndSymmetric) {
  RandomStream random = RandomStream(4).child("body_stiffness");
  const TetMesh mesh = test::box_mesh(2, 3, 2, Vec3(2.0, 3.0, 2.0));
  TetBody body(mesh, test::paper_body_material(), settings());
  body.set_positions(perturbed(mesh.rest_positions, 0.3, random));
  const LameParameters lame = lame_parameters(1e4, 0.45);
  MatX expected = MatX::Zero(3 * mesh.node_count(), 3 * mesh.node_count());
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    const TetRestData rest = tet_rest_data(element_positions(mesh, mesh.rest_positions, e));
    const Mat12 k = tet_stiffness(rest, lame, element_positions(mesh, body.positions(), e));
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        expected.block<3, 3>(3 * mesh.tets(a, e), 3 * mesh.tets(b, e)) +=
            k.block<3, 3>(3 * a, 3 * b);
      }
    }
  }
  const MatX k = MatX(body.stiffness_matrix());
  EXPECT_TRUE(test::matrices_near(k, expected, 1e-12));
  EXPECT_EQ(k, MatX(k.transpose()));  // bit for bit
}

TEST(TetBody, ElasticForceIsMinusTheEnergyGradient) {
  RandomStream random = RandomStream(4).child("body_force");
  const TetMesh mesh = test::box_mesh(2, 2, 2, Vec3(2.0, 2.0, 2.0));
  TetBody body(mesh, test::paper_body_material(), settings());
  const Mat3X x = perturbed(mesh.rest_positions, 0.3, random);
  const auto energy = [&](const VecX& d) {
    body.set_positions(x + Eigen::Map<const Mat3X>(d.data(), 3, mesh.node_count()));
    return body.elastic_energy();
  };
  body.set_positions(x);
  const Mat3X f = body.elastic_forces();
  EXPECT_TRUE(test::gradient_matches_finite_differences(
      energy, -Eigen::Map<const VecX>(f.data(), f.size()), 1e-6, 1e-6));
}

TEST(TetBody, NoForceUnderRigidRotationsOfTheWholeBody) {
  const TetMesh mesh = test::ball_mesh(2, 3.0);
  TetBody body(mesh, test::paper_body_material(), settings());
  for (const double degrees : {90.0, 179.0}) {
    const Mat3 r =
        Eigen::AngleAxisd(degrees * M_PI / 180, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    body.set_positions((r * mesh.rest_positions).colwise() + Vec3(4, -2, 7));
    EXPECT_LT(body.elastic_forces().cwiseAbs().maxCoeff(), 1e-9 * 1e4) << degrees;
    EXPECT_LT(body.elastic_energy(), 1e-18 * 1e4) << degrees;
  }
}

TEST(TetBody, SystemMatrixIsMassPlusStiffnessOverFreeNodesAndPositiveDefinite) {
  RandomStream random = RandomStream(4).child("body_system");
  const TetMesh mesh = test::ball_mesh(2, 3.0);
  const std::vector<Eigen::Index> core = select_core_nodes(mesh, 1.0);
  const Material material = test::paper_body_material();
  TetBody body(mesh, material, settings(core));
  body.set_positions(perturbed(mesh.rest_positions, 0.3, random));
  const MatX k = MatX(body.stiffness_matrix());
  const double h = kPaperTimeStep;
  ASSERT_EQ(body.free_motion(), StepStatus::ok);
  const double alpha = 1 + h * material.rayleigh_mass_per_s;
  const double beta = h * material.rayleigh_stiffness_s + h * h;
  std::vector<Eigen::Index> free_dofs;
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
    if (body.dof_index(i) < 0) continue;
    EXPECT_EQ(body.dof_index(i), static_cast<Eigen::Index>(free_dofs.size()));
    for (int d = 0; d < 3; ++d) free_dofs.push_back(3 * i + d);
  }
  ASSERT_EQ(static_cast<Eigen::Index>(free_dofs.size()), body.dof_count());
  MatX expected(body.dof_count(), body.dof_count());
  for (Eigen::Index r = 0; r < body.dof_count(); ++r) {
    for (Eigen::Index c = 0; c < body.dof_count(); ++c) {
      const Eigen::Index i = free_dofs[static_cast<size_t>(r)],
                         j = free_dofs[static_cast<size_t>(c)];
      expected(r, c) = beta * k(i, j) + (i == j ? alpha * body.nodal_masses()[i / 3] : 0.0);
    }
  }
  const MatX a = dense_symmetric(body.system_matrix());
  EXPECT_TRUE(test::matrices_near(a, expected, 1e-12));
  const Eigen::SelfAdjointEigenSolver<MatX> eig(a);
  EXPECT_GT(eig.eigenvalues()[0], 0.0);
}

TEST(TetBody, CoreIsEliminatedAndFollowsItsTarget) {
  const TetMesh mesh = test::ball_mesh(3, 4.0, Vec3(10, 20, 30));
  const std::vector<Eigen::Index> core = select_core_nodes(mesh, 1.5);
  TetBody body(mesh, test::paper_body_material(), settings(core));
  EXPECT_EQ(body.dof_count(), 3 * (mesh.node_count() - static_cast<Eigen::Index>(core.size())));
  for (const Eigen::Index i : core) EXPECT_EQ(body.dof_index(i), -1);
  const Vec3 shift(0.03, -0.02, 0.01);
  body.set_core_target(body.rest_centroid() + shift);
  ASSERT_EQ(body.free_motion(), StepStatus::ok);
  for (const Eigen::Index i : core) {
    EXPECT_EQ(body.positions().col(i), Vec3(mesh.rest_positions.col(i) + shift));
    EXPECT_LT((body.velocities().col(i) - shift / kPaperTimeStep).norm(), 1e-12);
  }
  // The free nodes were dragged along, less than the core.
  const Eigen::Index surface = 0;  // a corner of the mapped cube lies on the sphere
  const double moved =
      (body.positions().col(surface) - mesh.rest_positions.col(surface)).dot(shift);
  EXPECT_GT(moved, 0.0);
  EXPECT_LT(moved, shift.squaredNorm());
}

// Without mass damping a rigid translation is a solution: the body moving with its core stays
// undeformed, so the elimination couples core and free nodes consistently.
TEST(TetBody, TranslatesRigidlyWithItsCore) {
  const TetMesh mesh = test::ball_mesh(2, 3.0);
  Material material = test::paper_body_material();
  material.rayleigh_mass_per_s = 0.0;
  TetBody body(mesh, material, settings(select_core_nodes(mesh, 1.0)));
  const Vec3 velocity(0.5, -1.0, 2.0);
  body.set_velocities(velocity.replicate(1, mesh.node_count()));
  const int steps = 20;
  for (int s = 1; s <= steps; ++s) {
    body.set_core_target(body.rest_centroid() + s * kPaperTimeStep * velocity);
    ASSERT_EQ(body.free_motion(), StepStatus::ok);
  }
  const Mat3X expected = mesh.rest_positions.colwise() + steps * kPaperTimeStep * velocity;
  EXPECT_LT((body.positions() - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((body.velocities().colwise() - velocity).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(TetBody, SolveAndApplyImpulseUseTheStepsFactorisation) {
  RandomStream random = RandomStream(4).child("body_impulse");
  const TetMesh mesh = test::ball_mesh(2, 3.0);
  const std::vector<Eigen::Index> core = select_core_nodes(mesh, 1.0);
  TetBody body(mesh, test::paper_body_material(), settings(core));
  body.set_positions(perturbed(mesh.rest_positions, 0.2, random));
  ASSERT_EQ(body.free_motion(), StepStatus::ok);
  const MatX a = dense_symmetric(body.system_matrix());
  MatX rhs(body.dof_count(), 5);
  for (Eigen::Index i = 0; i < rhs.size(); ++i) rhs.data()[i] = random.normal();
  MatX out(body.dof_count(), 5);
  body.solve(rhs, out);
  EXPECT_LT((a * out - rhs).cwiseAbs().maxCoeff(), 1e-9 * rhs.cwiseAbs().maxCoeff());

  const Mat3X x0 = body.positions(), v0 = body.velocities();
  const VecX g = rhs.col(0);
  const VecX dv = a.ldlt().solve(g);
  body.apply_impulse(g);
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
    const Eigen::Index d = body.dof_index(i);
    const Vec3 expected_dv = d < 0 ? Vec3::Zero() : Vec3(dv.segment<3>(d));
    EXPECT_LT((body.velocities().col(i) - v0.col(i) - expected_dv).norm(), 1e-9 * dv.norm());
    EXPECT_LT((body.positions().col(i) - x0.col(i) - kPaperTimeStep * expected_dv).norm(),
              1e-11 * dv.norm());
  }
}

// Summing the rows of A Δv = b + r + Hᵀλ: K's rows sum to zero (translation invariance), so
//   α Σ m_i Δv_i = h Σ f_ext − h r_M Σ m_i v_i + Σ reactions · h + Σ impulses,
// an identity the reported core reactions must satisfy at every step.
TEST(TetBody, CoreReactionsCloseTheMomentumBalance) {
  RandomStream random = RandomStream(4).child("body_momentum");
  const TetMesh mesh = test::ball_mesh(3, 4.0);
  const Material material = test::paper_body_material();
  TetBody body(mesh, material, settings(select_core_nodes(mesh, 1.5)));
  Mat3X f_ext = Mat3X::Zero(3, mesh.node_count());
  f_ext.col(0) = Vec3(100, -50, 20);
  f_ext.col(mesh.node_count() - 1) = Vec3(-10, 40, 70);
  body.set_external_forces(f_ext);
  body.set_velocities(perturbed(Mat3X::Zero(3, mesh.node_count()), 1.0, random));
  const double h = kPaperTimeStep, alpha = 1 + h * material.rayleigh_mass_per_s;
  const VecX& m = body.nodal_masses();
  for (int s = 0; s < 5; ++s) {
    body.set_core_target(body.rest_centroid() + Vec3(0.01 * s, 0, 0));
    const Mat3X v0 = body.velocities();
    ASSERT_EQ(body.free_motion(), StepStatus::ok);
    VecX g(body.dof_count());
    for (Eigen::Index i = 0; i < g.size(); ++i) g[i] = 1e-3 * random.normal();
    body.apply_impulse(g);
    const Vec3 lhs = alpha * (body.velocities() - v0) * m;
    Vec3 impulses = Vec3::Zero();
    for (Eigen::Index i = 0; i < g.size(); ++i) impulses[i % 3] += g[i];
    const Vec3 rhs = h * f_ext.rowwise().sum() - h * material.rayleigh_mass_per_s * v0 * m +
                     h * body.core_reaction_forces().rowwise().sum() + impulses;
    EXPECT_LT((lhs - rhs).norm(), 1e-9 * (h * f_ext.cwiseAbs().sum())) << s;
  }
}

TEST(TetBody, SameBitsForAnyThreadCount) {
  RandomStream random = RandomStream(4).child("body_threads");
  const TetMesh mesh = test::ball_mesh(5, 6.0);
  const Mat3X x0 = perturbed(mesh.rest_positions, 0.3, random);
  const auto run = [&](int threads) {
    tbb::global_control control(tbb::global_control::max_allowed_parallelism, threads);
    tbb::task_arena arena(threads);
    Mat3X result;
    arena.execute([&] {
      TetBody body(mesh, test::paper_body_material(), settings(select_core_nodes(mesh, 1.8)));
      body.set_positions(x0);
      for (int s = 0; s < 5; ++s) {
        body.set_core_target(body.rest_centroid() + Vec3(0.02 * s, 0, 0));
        EXPECT_EQ(body.free_motion(), StepStatus::ok);
      }
      result = body.positions();
    });
    return result;
  };
  const Mat3X one = run(1);
  EXPECT_EQ(run(8), one);
  EXPECT_EQ(run(3), one);
}

TEST(TetBody, ReportsNonFiniteState) {
  const TetMesh mesh = test::box_mesh(1, 1, 1, Vec3(1, 1, 1));
  TetBody body(mesh, test::paper_body_material(), settings({0}));
  Mat3X x = mesh.rest_positions;
  x(1, 3) = std::numeric_limits<double>::quiet_NaN();
  body.set_positions(x);
  EXPECT_EQ(body.free_motion(), StepStatus::not_finite);
}

TEST(TetBody, VonMisesOfAHomogeneousUniaxialStretch) {
  const TetMesh mesh = test::box_mesh(2, 2, 2, Vec3(2, 2, 2));
  TetBody body(mesh, test::paper_body_material(), settings());
  const double strain = 0.01, nu = 0.45;
  const Mat3 f = Vec3(1 + strain, 1 - nu * strain, 1 - nu * strain).asDiagonal();
  body.set_positions(f * mesh.rest_positions);
  const VecX stress = body.von_mises_stress();
  EXPECT_LT((stress.array() - 1e4 * strain).abs().maxCoeff(), 1e-9 * 1e4 * strain);
}

TEST(TetBody, RejectsBadMeshesAndCores) {
  const Material material = test::paper_body_material();
  TetMesh mesh = test::box_mesh(1, 1, 1, Vec3(1, 1, 1));
  EXPECT_THROW(TetBody(mesh, material, settings({100})), NumericalError);
  EXPECT_THROW(TetBody(mesh, material, settings({1, 1})), NumericalError);
  TetMesh loose = mesh;
  loose.rest_positions.conservativeResize(3, mesh.node_count() + 1);
  loose.rest_positions.col(mesh.node_count()) = Vec3(5, 5, 5);
  EXPECT_THROW(TetBody(loose, material, settings()), NumericalError);
  Material bad = material;
  bad.density_mg_per_um3 = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(TetBody(mesh, bad, settings()), NumericalError);
  bad = material;
  bad.poisson = 0.5;
  EXPECT_THROW(TetBody(mesh, bad, settings()), NumericalError);
  EXPECT_THROW(TetBody(mesh, material, {0.0, 0.01, {}}), NumericalError);
  std::swap(mesh.tets(0, 2), mesh.tets(1, 2));
  EXPECT_THROW(TetBody(mesh, material, settings()), NumericalError);
}

TEST(TetCore, SelectsNodesWithinTheRadiusAndTheCentroidsTetrahedron) {
  const Vec3 center(3, -1, 2);
  const TetMesh mesh = test::ball_mesh(3, 4.0, center);
  EXPECT_LT((tet_mesh_centroid(mesh) - center).norm(), 1e-12);
  const std::vector<Eigen::Index> core = select_core_nodes(mesh, 2.0);
  Eigen::Index inside = 0;
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
    const bool near = (mesh.rest_positions.col(i) - center).norm() <= 2.0;
    inside += near ? 1 : 0;
    EXPECT_EQ(near, std::binary_search(core.begin(), core.end(), i)) << i;
  }
  EXPECT_EQ(static_cast<Eigen::Index>(core.size()), inside);
  // A radius below every node distance still gives a tetrahedron containing the centroid.
  TetMesh shifted = test::box_mesh(3, 3, 3, Vec3(3, 3, 3));
  const std::vector<Eigen::Index> small = select_core_nodes(shifted, 1e-3);
  ASSERT_EQ(small.size(), 4u);
  Mat34 x;
  for (int a = 0; a < 4; ++a) x.col(a) = shifted.rest_positions.col(small[static_cast<size_t>(a)]);
  EXPECT_LE((x.rowwise().mean() - Vec3(1.5, 1.5, 1.5)).norm(), 1.0);
}

}  // namespace
}  // namespace filosim
