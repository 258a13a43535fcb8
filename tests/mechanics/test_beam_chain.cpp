// BeamChain as a Component: masses and the floor, the implicit step against closed forms,
// energies, impulses, status reporting, and the conditioning of the root compliance.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <numbers>

#include "beam_test_support.h"
#include "mechanics/beam_chain.h"
#include "mechanics/rotation.h"
#include "support/finite_difference.h"

namespace filosim {
namespace {

constexpr double kRadius = 0.15, kSegment = 0.25;  // µm
constexpr double kStep = 0.01;                     // s
constexpr double kPi = std::numbers::pi;

// The chain alone, as these tests take it apart: its floor whole, no medium.
BeamChainSettings bare(double min_mass_ratio) { return {kStep, min_mass_ratio, 0.0, 0.0}; }

BeamChain paper_chain(const test::ChainShape& shape, double min_mass_ratio = 0.01) {
  return BeamChain(shape.positions, shape.rotations, kRadius, test::paper_filopodium_material(),
                   bare(min_mass_ratio));
}

SparseRowMatrix root_rows(const BeamChain& chain) {
  SparseRowMatrix rows(6, chain.dof_count());
  for (int r = 0; r < 6; ++r) rows.insert(r, r) = 1.0;
  return rows;
}

TEST(BeamChain, PhysicalMassesSumToTheChainsMass) {
  const BeamChain chain = paper_chain(test::arc_chain(12, kSegment, 1.0), 0.0);
  const Material m = test::paper_filopodium_material();
  double total = 0.0;
  for (Eigen::Index i = 0; i < chain.node_count(); ++i) total += chain.node_mass(i).mass_mg;
  const double expected = m.density_mg_per_um3 * kPi * kRadius * kRadius * 12 * kSegment;
  EXPECT_NEAR(total, expected, 1e-14 * expected);
  EXPECT_EQ(chain.mass_floored_nodes(), 0);
  // An inner node of a straight chain: two half elements, m r²/2 about the axis.
  const BeamChain straight = paper_chain(test::straight_chain(4, kSegment), 0.0);
  const BeamNodeMass& inner = straight.node_mass(2);
  EXPECT_NEAR(inner.inertia_local(0, 0), inner.mass_mg * kRadius * kRadius / 2, 1e-30);
  EXPECT_NEAR(inner.inertia_local(1, 1),
              inner.mass_mg * (kRadius * kRadius / 4 + kSegment * kSegment / 12), 1e-30);
}

TEST(BeamChain, MassFloorRaisesEveryNodeAtCellScale) {
  const double c = 0.01;
  const BeamChain chain = paper_chain(test::straight_chain(10, kSegment), c);
  EXPECT_EQ(chain.mass_floored_nodes(), chain.node_count());
  // The floor against the rest stiffness diagonal, from the element tangents at rest.
  const BeamChain physical = paper_chain(test::straight_chain(10, kSegment), 0.0);
  const double h2 = kStep * kStep;
  const Mat12 k = beam_gauss_newton_stiffness(chain.elements()[0],
                                              {chain.positions().col(0), chain.rotations()[0],
                                               chain.positions().col(1), chain.rotations()[1]});
  // Node 0 touches one element: translational floor at its largest stiffness (axial EA/L),
  // rotational floor per axis (torsion GJ/L, bending (4+φ)EI/((1+φ)L)).
  const BeamSection& s = chain.section();
  EXPECT_NEAR(chain.node_mass(0).mass_mg, c * h2 * s.axial_rigidity_pn() / kSegment,
              1e-12 * chain.node_mass(0).mass_mg);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(chain.node_mass(0).inertia_local(a, a), c * h2 * k(3 + a, 3 + a),
                1e-12 * c * h2 * k(3 + a, 3 + a));
  // The physical mass is some 10⁻¹² of h²K: the floor is what holds the rigid modes.
  EXPECT_LT(physical.node_mass(5).mass_mg, 1e-9 * chain.node_mass(5).mass_mg);
}

TEST(BeamChain, RigidMotionIsDampedByRayleighMassAlone) {
  // For a rigid velocity K v = 0 and f_el = 0, so (1 + h r_M) M Δv = −h r_M M v:
  // v ← v / (1 + h r_M), for translation and rotation alike.
  BeamChain chain = paper_chain(test::arc_chain(10, kSegment, 1.5));
  RandomStream rng = RandomStream(5).child("rigid velocity");
  const Vec3 linear = rng.unit_vector(), angular = 2.0 * rng.unit_vector();
  Matrix6X v(6, chain.node_count());
  for (Eigen::Index i = 0; i < chain.node_count(); ++i)
    v.col(i) << linear + angular.cross(chain.positions().col(i)), angular;
  chain.set_state(chain.positions(), chain.rotations(), v);
  ASSERT_EQ(chain.free_motion(), StepStatus::ok);
  const double factor = 1.0 / (1.0 + kStep * test::paper_filopodium_material().rayleigh_mass_per_s);
  EXPECT_TRUE(test::matrices_near(chain.velocities(), factor * v, 1e-10));
}

TEST(BeamChain, StaysAtRestWithoutLoadAndMovesWithTheTipForce) {
  BeamChain chain = paper_chain(test::arc_chain(10, kSegment, 1.0));
  const Mat3X rest = chain.positions();
  for (int i = 0; i < 5; ++i) ASSERT_EQ(chain.free_motion(), StepStatus::ok);
  EXPECT_LT((chain.positions() - rest).norm(), 1e-12);
  EXPECT_LT(chain.velocities().norm(), 1e-10);
  // A free chain pushed at its tip: momentum grows by the impulse minus Rayleigh mass
  // damping, Σ m v_{t+h} = (Σ m v_t + h F) / (1 + h r_M) (K and f_el carry no net force).
  const Vec3 force(0, 20.0, 0);
  chain.set_tip_force(force);
  double total_mass = 0.0;
  for (Eigen::Index i = 0; i < chain.node_count(); ++i) total_mass += chain.node_mass(i).mass_mg;
  Vec3 momentum = Vec3::Zero();
  const double rm = test::paper_filopodium_material().rayleigh_mass_per_s;
  for (int step = 0; step < 3; ++step) {
    ASSERT_EQ(chain.free_motion(), StepStatus::ok);
    momentum = (momentum + kStep * force) / (1 + kStep * rm);
    Vec3 measured = Vec3::Zero();
    for (Eigen::Index i = 0; i < chain.node_count(); ++i)
      measured += chain.node_mass(i).mass_mg * chain.velocities().col(i).head<3>();
    EXPECT_TRUE(test::matrices_near(measured / total_mass, momentum / total_mass, 1e-9));
  }
}

TEST(BeamChain, EnergiesMatchClosedForms) {
  // Uniform stretch by ε: ½ EA ε² L_total.
  BeamChain chain = paper_chain(test::straight_chain(8, kSegment));
  const double strain = 0.03, total = 8 * kSegment;
  chain.set_state(chain.positions() * (1 + strain), chain.rotations(),
                  Matrix6X::Zero(6, chain.node_count()));
  const double ea = chain.section().axial_rigidity_pn();
  EXPECT_NEAR(chain.elastic_energy(), 0.5 * ea * strain * strain * total,
              1e-12 * ea * strain * strain * total);
  // A straight chain bent into a regular polygon (chords kept at L, frames turned by α per
  // node): pure bending, ½ EI α²/L per element whatever the shear parameter.
  const double alpha = 0.2;
  const test::ChainShape polygon = test::arc_chain(8, kSegment, 8 * alpha);
  chain.set_state(polygon.positions, polygon.rotations, Matrix6X::Zero(6, chain.node_count()));
  const double ei = chain.section().bending_rigidity_pn_um2();
  EXPECT_NEAR(chain.elastic_energy(), 8 * 0.5 * ei * alpha * alpha / kSegment,
              1e-10 * ei * alpha * alpha / kSegment);
  // Kinetic energy: ½ Σ m |v|² + ½ ωᵀ R I Rᵀ ω with the inertia turned by the node.
  Matrix6X v = Matrix6X::Zero(6, chain.node_count());
  v(1, 3) = 2.0;
  v(5, 4) = 3.0;
  const Quat turned(Eigen::AngleAxisd(0.7, Vec3::UnitY()));
  std::vector<Quat> q = chain.rotations();
  q[4] = turned * q[4];
  chain.set_state(chain.positions(), q, v);
  const Mat3 r = q[4].toRotationMatrix();
  const double expected = 0.5 * chain.node_mass(3).mass_mg * 4.0 +
                          0.5 * 9.0 * (r * chain.node_mass(4).inertia_local * r.transpose())(2, 2);
  EXPECT_NEAR(chain.kinetic_energy(), expected, 1e-14 * expected);
}

TEST(BeamChain, ElasticForcesVanishOnCurvedRestShapesAndBalance) {
  BeamChain chain = paper_chain(test::arc_chain(15, kSegment, 2.5));
  const double scale = chain.section().axial_rigidity_pn();
  EXPECT_LT(chain.elastic_forces().norm(), 1e-12 * scale);
  // Deformed: internal forces carry no net force and no net moment about the origin.
  RandomStream rng = RandomStream(5).child("balance");
  Mat3X x = chain.positions();
  std::vector<Quat> q = chain.rotations();
  for (Eigen::Index i = 0; i < chain.node_count(); ++i) {
    x.col(i) += 0.05 * rng.unit_vector();
    q[i] = rotate_spatially(q[i], 0.3 * rng.unit_vector());
  }
  chain.set_state(x, q, Matrix6X::Zero(6, chain.node_count()));
  const Matrix6X f = chain.elastic_forces();
  Vec3 net_force = f.topRows<3>().rowwise().sum(), net_moment = Vec3::Zero();
  for (Eigen::Index i = 0; i < chain.node_count(); ++i)
    net_moment += x.col(i).cross(f.col(i).head<3>()) + f.col(i).tail<3>();
  EXPECT_GT(f.norm(), 1.0);
  EXPECT_LT(net_force.norm(), 1e-12 * f.norm());
  EXPECT_LT(net_moment.norm(), 1e-12 * f.norm());
}

// The correction's velocity joins the free one, and the node turns by the whole step's
// exp(h ω) from its rotation at the step's start, as the linearised step does; composed onto the
// free rotation instead (exp(h Δω) exp(h ω_free) q_t), it would differ at second order in the
// angles, by radians where a free motion turns a node by radians.
TEST(BeamChain, ImpulseSolvesWithTheStepsFactorisationAndTurnsByTheExponentialMap) {
  BeamChain chain = paper_chain(test::arc_chain(10, kSegment, 1.0));
  chain.set_tip_force(Vec3(5, 10, 0));
  const std::vector<Quat> start = chain.rotations();
  ASSERT_EQ(chain.free_motion(), StepStatus::ok);
  const Mat3X x = chain.positions();
  const std::vector<Quat> q = chain.rotations();
  const Matrix6X v = chain.velocities();
  RandomStream rng = RandomStream(5).child("impulse");
  VecX g = VecX::Zero(chain.dof_count());
  g.segment<3>(0) = rng.unit_vector();
  g.segment<3>(3 + 6 * 4) = 0.1 * rng.unit_vector();
  // The step's A, rebuilt densely, gives the same Δv.
  const VecX dv = chain.system_matrix().to_dense().llt().solve(g);
  MatX out(chain.dof_count(), 1);
  chain.solve(g, out);
  EXPECT_LT((out.col(0) - dv).norm(), 1e-10 * dv.norm());
  chain.apply_impulse(g);
  const Matrix6X dv6 = Eigen::Map<const Matrix6X>(dv.data(), 6, chain.node_count());
  EXPECT_TRUE(test::matrices_near(chain.velocities(), v + dv6, 1e-10 * dv.norm()));
  EXPECT_TRUE(test::matrices_near(chain.positions(), x + kStep * dv6.topRows<3>(), 1e-12));
  for (Eigen::Index i = 0; i < chain.node_count(); ++i) {
    EXPECT_LT(chain.step_start_rotation(i).angularDistance(start[i]), 1e-15);
    const Vec3 turn = kStep * (v + dv6).col(i).tail<3>();
    EXPECT_LT((chain.rotation_since_step_start(i) - turn).norm(), 1e-15);
    const Quat expected = rotation_exp<double>(turn) * start[i];
    EXPECT_LT(chain.rotations()[i].angularDistance(expected), 1e-14);
    // Not the free rotation with the correction's turn composed onto it.
    const Quat composed = rotation_exp<double>(Vec3(kStep * dv6.col(i).tail<3>())) * q[i];
    EXPECT_GT(chain.rotations()[i].angularDistance(composed), 1e-12);
  }
  // The compliance of rows equals H A⁻¹ Hᵀ through solve().
  const SparseRowMatrix rows = root_rows(chain);
  MatX cols(chain.dof_count(), 6);
  chain.solve(MatX(rows.transpose()), cols);
  EXPECT_TRUE(test::matrices_near(chain.compliance(rows), MatX(rows) * cols,
                                  1e-10 * (MatX(rows) * cols).norm()));
}

TEST(BeamChain, BuildsFromFilopodiumGeometry) {
  const test::ChainShape shape = test::arc_chain(9, kSegment, 0.8);
  FilopodiumGeometry g;
  g.radius_um = kRadius;
  g.rest_positions = shape.positions;
  g.rest_rotations = shape.rotations;
  const BeamChain chain(g, test::paper_filopodium_material(), bare(0.01));
  const BeamChain direct = paper_chain(shape);
  EXPECT_EQ(chain.node_count(), 10);
  EXPECT_EQ(chain.dof_count(), 60);
  EXPECT_DOUBLE_EQ(chain.section().area_um2, kPi * kRadius * kRadius);
  for (Eigen::Index i = 0; i < 10; ++i)
    EXPECT_EQ(chain.node_mass(i).mass_mg, direct.node_mass(i).mass_mg);
  EXPECT_LT(chain.elastic_forces().norm(), 1e-12 * chain.section().axial_rigidity_pn());
}

TEST(BeamChain, SetStateRoundTripsAndNonFiniteStatesAreReported) {
  BeamChain chain = paper_chain(test::straight_chain(6, kSegment));
  chain.set_tip_force(Vec3(0, 3, 1));
  for (int i = 0; i < 3; ++i) ASSERT_EQ(chain.free_motion(), StepStatus::ok);
  BeamChain copy = paper_chain(test::straight_chain(6, kSegment));
  copy.set_state(chain.positions(), chain.rotations(), chain.velocities());
  copy.set_tip_force(Vec3(0, 3, 1));
  ASSERT_EQ(chain.free_motion(), StepStatus::ok);
  ASSERT_EQ(copy.free_motion(), StepStatus::ok);
  EXPECT_TRUE(test::matrices_near(copy.positions(), chain.positions(), 0.0));
  EXPECT_TRUE(test::matrices_near(copy.velocities(), chain.velocities(), 0.0));

  const Mat3X before = chain.positions();
  chain.set_tip_force(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  EXPECT_EQ(chain.free_motion(), StepStatus::not_finite);
  EXPECT_TRUE(test::matrices_near(chain.positions(), before, 0.0));  // left as it was
  chain.set_tip_force(Vec3::Zero());
  Mat3X broken = before;
  broken(1, 2) = std::numeric_limits<double>::infinity();
  chain.set_state(broken, chain.rotations(), chain.velocities());
  EXPECT_EQ(chain.free_motion(), StepStatus::not_finite);
}

/// H A⁻¹ Hᵀ for the 6 root rows of a 6n × 6n system, in long double by a dense LU.
Mat6 root_compliance_long_double(const MatX& a) {
  using MatL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  const MatL al = a.cast<long double>();
  const MatL rhs = MatL::Identity(a.rows(), 6);
  return al.partialPivLu().solve(rhs).topRows(6).cast<double>();
}

TEST(BeamChain, RootComplianceOfAFreeChainIsAccurateWithTheMassFloor) {
  // The paper's filopodium (E = 500 kPa, ν = 0.4, Rayleigh 0.1/s and 0.1 s, r = 0.15 µm,
  // segments of 0.25 µm, 1000 kg/m³), free, h = 0.01 s, min_mass_ratio 0.01: its rigid modes
  // are held only by the (floored) mass, and the root compliance must stay accurate.
  for (const double floor : {0.01, 0.0}) {
    BeamChain chain = paper_chain(test::arc_chain(40, kSegment, 1.0), floor);
    chain.set_tip_force(Vec3(0, 0, 150.0));
    for (int i = 0; i < 3; ++i) ASSERT_EQ(chain.free_motion(), StepStatus::ok);
    const MatX a = chain.system_matrix().to_dense();
    const Mat6 w = chain.compliance(root_rows(chain));
    const Mat6 reference = root_compliance_long_double(a);
    const double error = (w - reference).norm() / reference.norm();
    const Eigen::SelfAdjointEigenSolver<MatX> eig(a, Eigen::EigenvaluesOnly);
    const double condition = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
    std::printf(
        "free chain, min_mass_ratio %.2g: cond(A) %.2e, root compliance relative "
        "error %.2e against long double\n",
        floor, condition, error);
    if (floor > 0) {
      EXPECT_TRUE(w.allFinite());
      EXPECT_LT(error, 1e-8);
    }
  }
}

}  // namespace
}  // namespace filosim
