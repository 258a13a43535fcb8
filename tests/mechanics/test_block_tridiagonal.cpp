// The block Thomas factorisation against dense solves, on random SPD block-tridiagonal
// systems drawn from seeded streams.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <limits>

#include "common/random.h"
#include "mechanics/block_tridiagonal.h"
#include "support/finite_difference.h"

namespace filosim {
namespace {

Mat6 random_block(RandomStream& rng) {
  Mat6 b;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) b(i, j) = rng.uniform(-1.0, 1.0);
  return b;
}

/// A random symmetric block-tridiagonal B shifted to A = B + (margin (λ_max − λ_min) − λ_min) I:
/// SPD with condition number (1 + margin) / margin, whatever n.
BlockTridiagonal random_spd(RandomStream& rng, Eigen::Index n, double margin) {
  BlockTridiagonal a(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Mat6 g = random_block(rng);
    a.diagonal(i) = g + g.transpose();
    if (i + 1 < n) a.lower(i) = random_block(rng);
  }
  const Eigen::SelfAdjointEigenSolver<MatX> eig(a.to_dense(), Eigen::EigenvaluesOnly);
  const double lo = eig.eigenvalues().minCoeff(), hi = eig.eigenvalues().maxCoeff();
  for (Eigen::Index i = 0; i < n; ++i)
    a.diagonal(i) += (margin * (hi - lo) - lo) * Mat6::Identity();
  return a;
}

MatX random_matrix(RandomStream& rng, Eigen::Index rows, Eigen::Index cols) {
  MatX m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = rng.normal();
  return m;
}

double relative_error(const MatX& a, const MatX& b) { return (a - b).norm() / b.norm(); }

TEST(BlockTridiagonal, MultiplyAndDenseAgree) {
  RandomStream rng = RandomStream(11).child("multiply");
  const BlockTridiagonal a = random_spd(rng, 7, 0.5);
  const MatX x = random_matrix(rng, a.size(), 3);
  EXPECT_LT(relative_error(a.multiply(x), a.to_dense() * x), 1e-14);
  const MatX dense = a.to_dense();
  EXPECT_TRUE(test::matrices_near(dense, dense.transpose(), 0.0));
}

TEST(BlockTridiagonal, SolveEqualsDenseSolve) {
  RandomStream rng = RandomStream(11).child("solve");
  for (const Eigen::Index n : {1, 2, 3, 10, 41, 100}) {
    for (const double margin : {1.0, 1e-2, 1e-4}) {
      const BlockTridiagonal a = random_spd(rng, n, margin);
      BlockTridiagonalCholesky factor;
      ASSERT_EQ(factor.factorize(a), StepStatus::ok) << n;
      const MatX b = random_matrix(rng, a.size(), 4);
      const MatX dense = a.to_dense().llt().solve(b);
      EXPECT_LT(relative_error(factor.solve(b), dense), 1e-10) << n << " " << margin;
      // One right-hand side at a time gives the same columns.
      for (int k = 0; k < 4; ++k)
        EXPECT_LT(relative_error(factor.solve(b.col(k)), dense.col(k)), 1e-10);
      // And it is a solve: the residual is at roundoff.
      EXPECT_LT(relative_error(a.multiply(factor.solve(b)), b), 1e-10);
    }
  }
}

TEST(BlockTridiagonal, ComplianceEqualsDenseHAinvHt) {
  RandomStream rng = RandomStream(11).child("compliance");
  const Eigen::Index n = 40;
  const BlockTridiagonal a = random_spd(rng, n, 0.3);
  BlockTridiagonalCholesky factor;
  ASSERT_EQ(factor.factorize(a), StepStatus::ok);
  // Rows as the constraint layer writes them: a root block (6 rows on node 0), contacts on a
  // segment (weights on two neighbouring nodes' positions), a row on a far node, an empty row.
  std::vector<Eigen::Triplet<double>> t;
  for (int r = 0; r < 6; ++r) t.emplace_back(r, r, 1.0);
  for (int r = 6; r < 9; ++r) {
    const Eigen::Index node = rng.uniform_int(1, n - 2);
    const double w = rng.uniform();
    const Vec3 normal = rng.unit_vector();
    for (int k = 0; k < 3; ++k) {
      t.emplace_back(r, 6 * node + k, (1 - w) * normal(k));
      t.emplace_back(r, 6 * (node + 1) + k, w * normal(k));
    }
  }
  t.emplace_back(9, 6 * (n - 1) + 4, 2.0);
  SparseRowMatrix h(11, a.size());
  h.setFromTriplets(t.begin(), t.end());
  const MatX hd = MatX(h);
  const MatX dense = hd * a.to_dense().llt().solve(hd.transpose());
  const MatX w = factor.compliance(h);
  EXPECT_LT(relative_error(w, dense), 1e-10);
  EXPECT_TRUE(test::matrices_near(w, w.transpose(), 1e-12 * w.norm()));
  EXPECT_EQ(w.row(10).norm(), 0.0);
  // Rows touching only the far end: the sweep starts there and still gives the exact block.
  SparseRowMatrix tail = h.middleRows(6, 4);
  EXPECT_LT(relative_error(factor.compliance(tail), dense.block(6, 6, 4, 4)), 1e-10);
}

TEST(BlockTridiagonal, ReportsIndefiniteSingularAndNonFiniteSystems) {
  RandomStream rng = RandomStream(11).child("status");
  BlockTridiagonalCholesky factor;
  BlockTridiagonal a = random_spd(rng, 12, 0.5);
  ASSERT_EQ(factor.factorize(a), StepStatus::ok);
  // Indefinite: a negative direction in one block, hidden from the diagonal blocks' own
  // definiteness by the coupling.
  BlockTridiagonal indefinite = a;
  indefinite.diagonal(5) -= 50.0 * Mat6::Identity();
  EXPECT_EQ(factor.factorize(indefinite), StepStatus::not_positive_definite);
  EXPECT_EQ(factor.status(), StepStatus::not_positive_definite);
  // Singular: two identical rows and columns.
  BlockTridiagonal singular(2);
  singular.diagonal(0) = singular.diagonal(1) = Mat6::Identity();
  singular.lower(0) = Mat6::Identity();
  EXPECT_EQ(factor.factorize(singular), StepStatus::not_positive_definite);
  // NaN or Inf anywhere.
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    BlockTridiagonal broken = a;
    broken.lower(7)(2, 3) = bad;
    EXPECT_EQ(factor.factorize(broken), StepStatus::not_finite);
  }
}

}  // namespace
}  // namespace filosim
