#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <numbers>

#include "mechanics/beam_section.h"
#include "support/finite_difference.h"

namespace filosim {
namespace {

TEST(BeamSection, CircularSectionConstants) {
  const double r = 0.15, pi = std::numbers::pi;
  const BeamSection s = circular_beam_section(r, 500e3, 0.4);
  EXPECT_DOUBLE_EQ(s.area_um2, pi * r * r);
  EXPECT_DOUBLE_EQ(s.second_moment_um4, pi * r * r * r * r / 4);
  EXPECT_DOUBLE_EQ(s.polar_moment_um4, pi * r * r * r * r / 2);
  EXPECT_DOUBLE_EQ(s.shear_modulus_pa, 500e3 / 2.8);
  EXPECT_DOUBLE_EQ(s.shear_coefficient, 6 * 1.4 / (7 + 2.4));  // Cowper 1966
  EXPECT_DOUBLE_EQ(shear_parameter(s, 0.25),
                   12 * s.young_pa * s.second_moment_um4 /
                       (s.shear_coefficient * s.shear_modulus_pa * s.area_um2 * 0.0625));
}

TEST(BeamSection, LocalStiffnessIsSymmetricWithTheRigidModesAsNullSpace) {
  const double L = 0.25;
  const Mat12 k = timoshenko_local_stiffness(circular_beam_section(0.15, 500e3, 0.4), L);
  EXPECT_TRUE(test::matrices_near(k, k.transpose(), 0.0));
  Eigen::Matrix<double, 12, 6> rigid = Eigen::Matrix<double, 12, 6>::Zero();
  for (int i = 0; i < 3; ++i) {
    rigid(i, i) = rigid(6 + i, i) = 1.0;              // translations
    rigid(3 + i, 3 + i) = rigid(9 + i, 3 + i) = 1.0;  // rotations about node a ...
  }
  rigid(6 + 1, 5) = L;   // ... about z: node b rises along y
  rigid(6 + 2, 4) = -L;  // ... about y: node b sinks along z
  EXPECT_LT((k * rigid).norm(), 1e-10 * k.norm());
  const Eigen::SelfAdjointEigenSolver<Mat12> eig(k);
  EXPECT_GT(eig.eigenvalues()(6), 1e-6 * k.norm());  // exactly six zero modes
}

TEST(BeamSection, SingleElementCantileverIsTimoshenkoExact) {
  // Node a clamped, tip load P along y at node b: v = PL³/(3EI) + PL/(κGA), θ = PL²/(2EI).
  const double L = 0.6, P = 1.0;
  const BeamSection s = circular_beam_section(0.15, 500e3, 0.4);
  const Mat12 k = timoshenko_local_stiffness(s, L);
  const Eigen::Matrix<double, 6, 6> kbb = k.block<6, 6>(6, 6);
  Vec6 load = Vec6::Zero();
  load(1) = P;
  const Vec6 u = kbb.ldlt().solve(load);
  const double ei = s.bending_rigidity_pn_um2();
  EXPECT_NEAR(u(1), P * L * L * L / (3 * ei) + P * L / s.shear_rigidity_pn(), 1e-12 * u(1));
  EXPECT_NEAR(u(5), P * L * L / (2 * ei), 1e-12 * u(5));
}

}  // namespace
}  // namespace filosim
