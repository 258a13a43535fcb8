// The corotational tetrahedron (mechanics/tet_element.h) against finite differences, closed
// forms and the invariants every element type is held to (zero force at rest and under any
// rigid motion, ...), on random elements: moderately deformed, nearly flattened, inverted, and
// slivers at rest.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/random.h"
#include "mechanics/tet_element.h"
#include "support/finite_difference.h"
#include "tet_test_elements.h"

namespace filosim {
namespace {

using test::flatten;
using test::unflatten;

const LameParameters kPaperBody = lame_parameters(1e4, 0.45);  // E = 10 kPa, ν = 0.45

struct Sample {
  std::string kind;
  TetRestData rest;
  Mat34 x;
  double step;  // finite-difference step [µm]
};

// The central-difference step, 1e-5 of the shortest altitude of the rest element: smaller,
// roundoff in the energy (~1e-15 relative, through the SVD) dominates; larger, truncation does
// on slivers.
double fd_step(const TetRestData& rest) {
  double largest_face = 0.0;
  for (int skip = 0; skip < 4; ++skip) {
    Mat3 p;
    int f = 0;
    for (int a = 0; a < 4; ++a) {
      if (a != skip) p.col(f++) = rest.rest_positions.col(a);
    }
    largest_face =
        std::max(largest_face, 0.5 * (p.col(1) - p.col(0)).cross(p.col(2) - p.col(0)).norm());
  }
  return 1e-5 * 3.0 * rest.volume_um3 / largest_face;
}

// Twenty random elements of each kind; every deformation also rotates and translates.
std::vector<Sample> samples() {
  RandomStream random = RandomStream(4).child("tet_element_samples");
  std::vector<Sample> out;
  for (int s = 0; s < 20; ++s) {
    const Vec3 t(random.uniform(-5, 5), random.uniform(-5, 5), random.uniform(-5, 5));
    const Mat34 rest = test::random_rest_tet(random);
    const Vec3 moderate(random.uniform(0.7, 1.4), random.uniform(0.7, 1.4),
                        random.uniform(0.7, 1.4));
    const Vec3 flat(random.uniform(0.8, 1.2), random.uniform(0.8, 1.2), 1e-3);
    const Vec3 inverted(random.uniform(0.8, 1.2), random.uniform(0.8, 1.2),
                        -random.uniform(0.1, 0.5));
    for (const auto& [kind, stretches] :
         {std::pair{"moderate", moderate}, std::pair{"nearly flat", flat},
          std::pair{"inverted", inverted}}) {
      const Mat3 f = test::deformation_with_stretches(random, stretches);
      const TetRestData data = tet_rest_data(rest);
      out.push_back({kind, data, test::deform(rest, f, t), fd_step(data)});
    }
    // A sliver at rest: the fourth node 2 % of an edge above the opposite face.
    Mat34 sliver = rest;
    sliver.col(3) =
        (rest.col(0) + rest.col(1) + rest.col(2)) / 3.0 +
        0.02 * (rest.col(1) - rest.col(0)).cross(rest.col(2) - rest.col(0)).normalized();
    const Mat3 f = test::deformation_with_stretches(random, moderate);
    const TetRestData data = tet_rest_data(sliver);
    out.push_back({"sliver", data, test::deform(sliver, f, t), fd_step(data)});
  }
  return out;
}

TEST(TetElement, ForceIsMinusTheEnergyGradient) {
  for (const Sample& s : samples()) {
    const auto energy = [&](const VecX& d) {
      return tet_energy(s.rest, kPaperBody, s.x + unflatten(d));
    };
    const VecX gradient = -flatten(tet_force(s.rest, kPaperBody, s.x));
    EXPECT_TRUE(test::gradient_matches_finite_differences(energy, gradient, s.step, 1e-6))
        << s.kind;
  }
}

TEST(TetElement, ConsistentTangentIsMinusTheForceJacobian) {
  for (const Sample& s : samples()) {
    const auto minus_force = [&](const VecX& d) -> VecX {
      return -flatten(tet_force(s.rest, kPaperBody, s.x + unflatten(d)));
    };
    const Mat12 k = tet_consistent_stiffness(s.rest, kPaperBody, s.x);
    EXPECT_TRUE(test::jacobian_matches_finite_differences(minus_force, k, s.step, 1e-4)) << s.kind;
  }
}

// The force is implemented through the first Piola–Kirchhoff stress; the definition is
// f = −R K_e (Rᵀx − X) and E = ½ (Rᵀx − X)ᵀ K_e (Rᵀx − X). Equal to roundoff, which a sliver's
// ill-conditioned D_m amplifies to ~1e-10.
TEST(TetElement, ForceAndEnergyEqualTheirCorotatedStiffnessForms) {
  for (const Sample& s : samples()) {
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

TEST(TetElement, NoForceAtRestOrUnderRigidMotion) {
  RandomStream random = RandomStream(4).child("rigid");
  for (int s = 0; s < 10; ++s) {
    const Mat34 rest = test::random_rest_tet(random);
    const TetRestData data = tet_rest_data(rest);
    const Vec3 axis = random.unit_vector();
    const Vec3 t(random.uniform(-5, 5), random.uniform(-5, 5), random.uniform(-5, 5));
    for (const double degrees : {0.0, 90.0, 179.0}) {
      const Mat3 r = Eigen::AngleAxisd(degrees * M_PI / 180.0, axis).toRotationMatrix();
      const Mat34 x = test::deform(rest, r, t);
      // Force scale of a 1 % strain: E · area.
      const double scale = 1e4 * 1.0;
      EXPECT_LT(tet_force(data, kPaperBody, x).cwiseAbs().maxCoeff(), 1e-10 * scale) << degrees;
      EXPECT_LT(tet_energy(data, kPaperBody, x), 1e-20 * scale) << degrees;
    }
  }
}

TEST(TetElement, AssembledTangentIsPositiveSemidefiniteWithSixRigidModes) {
  for (const Sample& s : samples()) {
    const Eigen::SelfAdjointEigenSolver<Mat12> eig(tet_stiffness(s.rest, kPaperBody, s.x));
    const Eigen::Matrix<double, 12, 1> values = eig.eigenvalues();  // ascending
    const double largest = values[11];
    EXPECT_LT(values.head<6>().cwiseAbs().maxCoeff(), 1e-10 * largest) << s.kind;
    EXPECT_GT(values[6], 1e-8 * largest) << s.kind;
  }
}

TEST(TetElement, ForceSumsToZeroAndHasNoMoment) {
  for (const Sample& s : samples()) {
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
  for (const Sample& s : samples()) {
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
