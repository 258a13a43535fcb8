#pragma once
// The invariants every element type is held to, one typed suite instantiated per element
// (test_tet_element.cpp, test_beam_element.cpp): the force is minus the energy's gradient and the
// consistent tangent minus the force's Jacobian (finite differences); rest and rigid motions
// cost nothing; the force turns with the element; the assembled tangent is positive
// semidefinite with exactly the six rigid modes free.
//
// A traits type T gives, for its Case (a rest element and a state of it), with kDofs unknowns:
//   static std::vector<Case> deformed();      random large deformations, rigidly moved
//   static std::vector<Case> rigidly_moved(); rest elements moved rigidly (up to 179°)
//   static double energy(const Case&, const VecX& d);  E at the state perturbed by d
//   static VecX force(const Case&, const VecX& d);     −∇E there (T's own sign convention
//                                                       turned into the force)
//   static MatX consistent_tangent(const Case&), assembled_tangent(const Case&);
//   static Case moved(const Case&, const Mat3& R, const Vec3& t);  state rigidly moved
//   static VecX turned(const VecX& force, const Mat3& R);           a force rotated by R
//   static double step(const Case&);                  the finite-difference step
//   static double force_scale(const Case&);           a force of a 1 % strain, for bounds
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "common/random.h"
#include "support/finite_difference.h"

namespace filosim {

template <class T>
class ElementInvariants : public ::testing::Test {};

TYPED_TEST_SUITE_P(ElementInvariants);

TYPED_TEST_P(ElementInvariants, ForceIsMinusTheEnergyGradient) {
  for (const auto& c : TypeParam::deformed()) {
    const auto energy = [&](const VecX& d) { return TypeParam::energy(c, d); };
    const VecX zero = VecX::Zero(TypeParam::kDofs);
    EXPECT_TRUE(test::gradient_matches_finite_differences(energy, -TypeParam::force(c, zero),
                                                          TypeParam::step(c), 1e-6));
  }
}

TYPED_TEST_P(ElementInvariants, ConsistentTangentIsMinusTheForceJacobian) {
  for (const auto& c : TypeParam::deformed()) {
    const auto minus_force = [&](const VecX& d) -> VecX { return -TypeParam::force(c, d); };
    EXPECT_TRUE(test::jacobian_matches_finite_differences(
        minus_force, TypeParam::consistent_tangent(c), TypeParam::step(c), 1e-4));
  }
}

TYPED_TEST_P(ElementInvariants, NoForceAtRestOrUnderRigidMotion) {
  for (const auto& c : TypeParam::rigidly_moved()) {
    const VecX zero = VecX::Zero(TypeParam::kDofs);
    const double scale = TypeParam::force_scale(c);
    EXPECT_LT(TypeParam::force(c, zero).cwiseAbs().maxCoeff(), 1e-10 * scale);
    EXPECT_LT(TypeParam::energy(c, zero), 1e-20 * scale);
  }
}

TYPED_TEST_P(ElementInvariants, ForceTurnsWithTheElement) {
  RandomStream random = RandomStream(7).child("objective");
  for (const auto& c : TypeParam::deformed()) {
    const Mat3 r = Eigen::AngleAxisd(random.uniform(0.0, 3.1), random.unit_vector()).matrix();
    const auto moved = TypeParam::moved(c, r, random.unit_vector());
    const VecX zero = VecX::Zero(TypeParam::kDofs);
    const VecX expected = TypeParam::turned(TypeParam::force(c, zero), r);
    EXPECT_LT((TypeParam::force(moved, zero) - expected).cwiseAbs().maxCoeff(),
              1e-9 * std::max(1.0, expected.cwiseAbs().maxCoeff()));
    const double e = TypeParam::energy(c, zero);
    EXPECT_NEAR(TypeParam::energy(moved, zero), e, 1e-10 * std::max(1.0, e));
  }
}

TYPED_TEST_P(ElementInvariants, AssembledTangentIsPositiveSemidefiniteWithSixRigidModes) {
  for (const auto& c : TypeParam::deformed()) {
    const MatX k = TypeParam::assembled_tangent(c);
    EXPECT_TRUE(test::matrices_near(k, k.transpose(), 1e-12 * k.norm()));
    const Eigen::SelfAdjointEigenSolver<MatX> eig(k);
    const VecX values = eig.eigenvalues();  // ascending
    const double largest = values[values.size() - 1];
    EXPECT_GT(values[0], -1e-10 * largest);
    EXPECT_LT(values.head(6).cwiseAbs().maxCoeff(), 1e-10 * largest);
    EXPECT_GT(values[6], 1e-8 * largest);
  }
}

REGISTER_TYPED_TEST_SUITE_P(ElementInvariants, ForceIsMinusTheEnergyGradient,
                            ConsistentTangentIsMinusTheForceJacobian,
                            NoForceAtRestOrUnderRigidMotion, ForceTurnsWithTheElement,
                            AssembledTangentIsPositiveSemidefiniteWithSixRigidModes);

}  // namespace filosim
