// The dense Cholesky factorisation of the subspace steps (mechanics/dense_cholesky.h) against
// Eigen's: the same solution to rounding on SPD matrices of the subspace steps' sizes, and a
// refusal of a matrix that is not positive definite or not finite.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "common/random.h"
#include "mechanics/dense_cholesky.h"

namespace filosim {
namespace {

MatX random_spd(Eigen::Index n, RandomStream& random) {
  MatX b(n, n);
  for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = random.normal();
  return b * b.transpose() + 1e-3 * MatX::Identity(n, n);
}

TEST(DenseCholesky, SolvesAsEigensLltDoes) {
  RandomStream random = RandomStream(5).child("dense_cholesky");
  for (const Eigen::Index n : {1, 7, 180, 531}) {
    const MatX a = random_spd(n, random);
    VecX b(n);
    for (Eigen::Index i = 0; i < n; ++i) b[i] = random.normal();
    DenseCholesky cholesky;
    ASSERT_TRUE(cholesky.factorize(a)) << n;
    const VecX x = cholesky.solve(b);
    const VecX expected = a.llt().solve(b);
    EXPECT_LT((x - expected).norm(), 1e-8 * expected.norm()) << n;
    EXPECT_LT((a * x - b).norm(), 1e-9 * (a.norm() * x.norm())) << n;
  }
}

TEST(DenseCholesky, RefusesAMatrixThatIsNotPositiveDefiniteOrNotFinite) {
  MatX indefinite(2, 2);
  indefinite << 1, 2, 2, 1;  // eigenvalues 3 and −1
  DenseCholesky cholesky;
  EXPECT_FALSE(cholesky.factorize(indefinite));
  MatX nan = MatX::Identity(3, 3);
  nan(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(cholesky.factorize(nan));
  EXPECT_THROW(cholesky.factorize(MatX(2, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace filosim
