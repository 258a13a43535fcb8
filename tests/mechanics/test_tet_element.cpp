// The corotational tetrahedron (mechanics/tet_element.h) against closed forms, on random
// elements: moderately deformed, nearly flattened, inverted, and slivers at rest (the
// invariants every element type is held to: test_element_invariants.cpp).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/random.h"
#include "element_invariants.h"
#include "mechanics/tet_element.h"
#include "support/finite_difference.h"
#include "tet_test_elements.h"

namespace filosim {
namespace {

using test::flatten;

const LameParameters kPaperBody = lame_parameters(1e4, 0.45);  // E = 10 kPa, ν = 0.45

// The tetrahedron for the invariant suite: 12 translational unknowns; tet_force is the force.
struct TetTraits {
  static constexpr int kDofs = 12;
  using Case = test::TetSample;
  static std::vector<Case> deformed() { return test::tet_samples(); }
  static std::vector<Case> rigidly_moved() {
    RandomStream random = RandomStream(4).child("rigid");
    std::vector<Case> out;
    for (int s = 0; s < 10; ++s) {
      const Mat34 rest = test::random_rest_tet(random);
      const Vec3 axis = random.unit_vector();
      const Vec3 t(random.uniform(-5, 5), random.uniform(-5, 5), random.uniform(-5, 5));
      for (const double degrees : {0.0, 90.0, 179.0}) {
        const Mat3 r = Eigen::AngleAxisd(degrees * M_PI / 180.0, axis).toRotationMatrix();
        out.push_back({"rigid", tet_rest_data(rest), test::deform(rest, r, t), 0.0});
      }
    }
    return out;
  }
  static double energy(const Case& c, const VecX& d) {
    return tet_energy(c.rest, kPaperBody, c.x + test::unflatten(d));
  }
  static VecX force(const Case& c, const VecX& d) {
    return flatten(tet_force(c.rest, kPaperBody, c.x + test::unflatten(d)));
  }
  static MatX consistent_tangent(const Case& c) {
    return tet_consistent_stiffness(c.rest, kPaperBody, c.x);
  }
  static MatX assembled_tangent(const Case& c) { return tet_stiffness(c.rest, kPaperBody, c.x); }
  static Case moved(const Case& c, const Mat3& r, const Vec3& t) {
    Case m = c;
    m.x = (r * c.x).colwise() + t;
    return m;
  }
  static VecX turned(const VecX& f, const Mat3& r) { return flatten(r * test::unflatten(f)); }
  static double step(const Case& c) { return c.step; }
  static double force_scale(const Case&) { return 1e4 * 1.0; }  // E · area of a 1 µm element
};

INSTANTIATE_TYPED_TEST_SUITE_P(Tet, ElementInvariants, TetTraits);

// The force is implemented through the first Piola–Kirchhoff stress; the definition is
// f = −R K_e (Rᵀx − X) and E = ½ (Rᵀx − X)ᵀ K_e (Rᵀx − X). Equal to roundoff, which a sliver's
// ill-conditioned D_m amplifies to ~1e-10.
TEST(TetElement, ForceAndEnergyEqualTheirCorotatedStiffnessForms) {
  for (const test::TetSample& s : test::tet_samples()) {
    const Mat3 r = polar_rotation(tet_deformation_gradient(s.rest, s.x)).rotation;
    const Vec12 u = flatten(r.transpose() * s.x - s.rest.rest_positions);
    const Mat12 ke = tet_rest_stiffness(s.rest, kPaperBody);
    Vec12 f = -ke * u;
    for (int a = 0; a < 4; ++a) f.segment<3>(3 * a) = (r * f.segment<3>(3 * a)).eval();
    const double scale = std::max(1.0, f.cwiseAbs().maxCoeff());
    EXPECT_LT((flatten(tet_force(s.rest, kPaperBody, s.x)) - f).cwiseAbs().maxCoeff(), 1e-9 * scale)
        << s.kind;
    const double energy = 0.5 * u.dot(ke * u);
    EXPECT_NEAR(tet_energy(s.rest, kPaperBody, s.x), energy, 1e-9 * std::max(1.0, energy))
        << s.kind;
  }
}

// K_e from the textbook Voigt form V Bᵀ C B, built independently of tet_stiffness_block.
TEST(TetElement, RestStiffnessEqualsTheVoigtForm) {
  RandomStream random = RandomStream(4).child("voigt");
  for (int s = 0; s < 10; ++s) {
    const TetRestData rest = tet_rest_data(test::random_rest_tet(random, 2.0));
    const double lambda = kPaperBody.lambda_pa, mu = kPaperBody.mu_pa;
    Mat6 c = Mat6::Zero();
    c.topLeftCorner<3, 3>().setConstant(lambda);
    c.topLeftCorner<3, 3>().diagonal().array() += 2 * mu;
    c.bottomRightCorner<3, 3>().diagonal().setConstant(mu);
    Eigen::Matrix<double, 6, 12> b = Eigen::Matrix<double, 6, 12>::Zero();
    for (int a = 0; a < 4; ++a) {
      const Vec3 g = rest.shape_gradients.col(a);
      b(0, 3 * a) = g.x();
      b(1, 3 * a + 1) = g.y();
      b(2, 3 * a + 2) = g.z();
      b(3, 3 * a + 1) = g.z(), b(3, 3 * a + 2) = g.y();  // γ_yz
      b(4, 3 * a) = g.z(), b(4, 3 * a + 2) = g.x();      // γ_xz
      b(5, 3 * a) = g.y(), b(5, 3 * a + 1) = g.x();      // γ_xy
    }
    const Mat12 voigt = rest.volume_um3 * b.transpose() * c * b;
    EXPECT_TRUE(test::matrices_near(tet_rest_stiffness(rest, kPaperBody), voigt, 1e-12));
  }
}

// The product without the blocks (what the warped free motion applies) against the 12×12
// tangent the blocks assemble, on deformed, flattened, inverted and sliver elements.
TEST(TetElement, StiffnessProductEqualsTheAssembledTangentTimesTheVector) {
  RandomStream random = RandomStream(4).child("stiffness_product");
  for (const test::TetSample& s : test::tet_samples()) {
    const Mat3 r = polar_rotation(tet_deformation_gradient(s.rest, s.x)).rotation;
    const Mat34 gradients = r * s.rest.shape_gradients;
    Mat34 v;
    for (Eigen::Index i = 0; i < v.size(); ++i) v.data()[i] = random.normal();
    const Vec12 expected = tet_stiffness(s.rest, kPaperBody, s.x) * flatten(v);
    const Vec12 product =
        flatten(tet_stiffness_product(gradients, s.rest.volume_um3, kPaperBody, v));
    EXPECT_LT((product - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff())
        << s.kind;
  }
}

TEST(TetElement, AssembledTangentEqualsConsistentAtRestAndUnderRotations) {
  RandomStream random = RandomStream(4).child("rotations");
  for (int s = 0; s < 10; ++s) {
    const Mat34 rest = test::random_rest_tet(random);
    const TetRestData data = tet_rest_data(rest);
    const Vec3 t(random.uniform(-5, 5), random.uniform(-5, 5), random.uniform(-5, 5));
    for (const Mat3& r : {Mat3(Mat3::Identity()), test::random_rotation(random)}) {
      const Mat34 x = test::deform(rest, r, t);
      EXPECT_TRUE(test::matrices_near(tet_stiffness(data, kPaperBody, x),
                                      tet_consistent_stiffness(data, kPaperBody, x), 1e-10));
    }
    // Deformed, they differ by the ∂R/∂x terms the system drops: the comparison can fail.
    const Mat34 x =
        test::deform(rest, test::deformation_with_stretches(random, Vec3(1.3, 1.0, 0.8)), t);
    EXPECT_FALSE(test::matrices_near(tet_stiffness(data, kPaperBody, x),
                                     tet_consistent_stiffness(data, kPaperBody, x), 1e-3));
  }
}

TEST(TetElement, ForceSumsToZeroAndHasNoMoment) {
  for (const test::TetSample& s : test::tet_samples()) {
    const Mat34 f = tet_force(s.rest, kPaperBody, s.x);
    Vec3 moment = Vec3::Zero();
    for (int a = 0; a < 4; ++a) moment += s.x.col(a).cross(f.col(a));
    const double scale = std::max(1.0, f.cwiseAbs().maxCoeff()) * (1.0 + s.x.cwiseAbs().maxCoeff());
    EXPECT_LT(f.rowwise().sum().norm(), 1e-11 * scale) << s.kind;
    EXPECT_LT(moment.norm(), 1e-11 * scale) << s.kind;
  }
}

// Irving et al. 2004: an element pushed through its opposite face is pushed back, with a
// restoring force growing with the inversion instead of a spurious rest state. (Only the exact
// mirror image, depth 1, is ambiguous: there all singular values are equal.)
TEST(TetElement, InvertedElementPushesBack) {
  RandomStream random = RandomStream(4).child("push_back");
  for (int s = 0; s < 10; ++s) {
    const Mat34 rest = test::random_rest_tet(random);
    const TetRestData data = tet_rest_data(rest);
    const Vec3 normal = (rest.col(1) - rest.col(0)).cross(rest.col(2) - rest.col(0)).normalized();
    const double height = normal.dot(rest.col(3) - rest.col(0));
    double previous = 0.0;
    for (const double depth : {0.2, 0.5, 0.8}) {  // fourth node below the face by depth · height
      Mat34 x = rest;
      x.col(3) -= (1.0 + depth) * height * normal;
      const double push = normal.dot(tet_force(data, kPaperBody, x).col(3));
      EXPECT_GT(push, previous) << depth;
      previous = push;
    }
  }
}

TEST(TetElement, PolarRotationIsProperAndStretchSymmetric) {
  for (const test::TetSample& s : test::tet_samples()) {
    const Mat3 f = tet_deformation_gradient(s.rest, s.x);
    const PolarRotation p = polar_rotation(f);
    EXPECT_LT((p.rotation.transpose() * p.rotation - Mat3::Identity()).norm(), 1e-13);
    EXPECT_NEAR(p.rotation.determinant(), 1.0, 1e-13);
    EXPECT_LT((p.rotation * p.stretch - f).norm(), 1e-12 * f.norm());
    // The inversion fix: det S carries det F's sign (an inverted element is a compression).
    EXPECT_EQ(p.stretch.determinant() < 0.0, f.determinant() < 0.0) << s.kind;
    EXPECT_NEAR(p.stretch.determinant(), f.determinant(), 1e-12);
  }
}

// Uniaxial stress σ_xx = E ε in a rotated frame: von Mises is E ε exactly (linear law).
TEST(TetElement, VonMisesOfUniaxialStressIsTheAxialStress) {
  RandomStream random = RandomStream(4).child("von_mises");
  const double young = 1e4, nu = 0.45, strain = 0.02;
  const LameParameters lame = lame_parameters(young, nu);
  for (int s = 0; s < 5; ++s) {
    const Mat34 rest = test::random_rest_tet(random);
    const Mat3 q = test::random_rotation(random);
    const Mat3 f = test::random_rotation(random) * q *
                   Vec3(1 + strain, 1 - nu * strain, 1 - nu * strain).asDiagonal() * q.transpose();
    EXPECT_NEAR(
        tet_von_mises_stress(tet_rest_data(rest), lame, test::deform(rest, f, Vec3::Zero())),
        young * strain, 1e-9 * young * strain);
  }
  // Pure hydrostatic stress has no von Mises part.
  EXPECT_NEAR(von_mises_stress(7.0 * Mat3::Identity()), 0.0, 1e-14);
}

TEST(TetElement, RejectsNonPositiveRestVolume) {
  RandomStream random = RandomStream(4).child("reject");
  Mat34 x = test::random_rest_tet(random);
  x.col(3).swap(x.col(2));  // negative orientation
  EXPECT_THROW(tet_rest_data(x), NumericalError);
}

}  // namespace
}  // namespace filosim
