// The CHOLMOD wrapper against dense factorisations, its statuses, and the BLAS it runs on.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <iostream>
#include <limits>
#include <vector>

#include "common/random.h"
#include "mechanics/sparse_cholesky.h"
#include "mechanics/sparse_cholesky_blas.h"

namespace filosim {
namespace {

// The 7-point Laplacian of an m³ grid plus `shift` on the diagonal, with seeded random
// off-diagonal weights: SPD for shift > 0, indefinite for a negative shift below −λ_min.
Eigen::SparseMatrix<double> grid_matrix(int m, double shift, RandomStream& random) {
  const int n = m * m * m;
  std::vector<Eigen::Triplet<double>> t;
  VecX diagonal = VecX::Constant(n, shift);
  const auto id = [m](int i, int j, int k) { return i + m * (j + m * k); };
  for (int k = 0; k < m; ++k) {
    for (int j = 0; j < m; ++j) {
      for (int i = 0; i < m; ++i) {
        const int a = id(i, j, k);
        for (const int b : {i + 1 < m ? id(i + 1, j, k) : -1, j + 1 < m ? id(i, j + 1, k) : -1,
                            k + 1 < m ? id(i, j, k + 1) : -1}) {
          if (b < 0) continue;
          const double w = random.uniform(0.5, 1.5);
          t.emplace_back(a, b, -w);
          t.emplace_back(b, a, -w);
          diagonal[a] += w;
          diagonal[b] += w;
        }
      }
    }
  }
  for (int a = 0; a < n; ++a) t.emplace_back(a, a, diagonal[a]);
  Eigen::SparseMatrix<double> full(n, n);
  full.setFromTriplets(t.begin(), t.end());
  return full;
}

SparseUpper upper_of(const Eigen::SparseMatrix<double>& full) {
  SparseUpper upper = full.triangularView<Eigen::Upper>();
  upper.makeCompressed();
  return upper;
}

TEST(SparseCholesky, SolvesManyRightHandSidesLikeADenseFactorisation) {
  RandomStream random = RandomStream(4).child("cholesky_solve");
  const Eigen::SparseMatrix<double> a = grid_matrix(10, 1e-3, random);
  SparseCholesky cholesky;
  cholesky.analyze(upper_of(a));
  ASSERT_EQ(cholesky.factorize(upper_of(a)), CholeskyStatus::ok);
  EXPECT_TRUE(cholesky.is_supernodal());
  MatX rhs(a.rows(), 7);
  for (Eigen::Index j = 0; j < rhs.cols(); ++j) {
    for (Eigen::Index i = 0; i < rhs.rows(); ++i) rhs(i, j) = random.normal();
  }
  MatX x(a.rows(), rhs.cols());
  cholesky.solve(rhs, x);
  const MatX dense = MatX(a).llt().solve(rhs);
  EXPECT_LT((x - dense).cwiseAbs().maxCoeff(), 1e-9 * dense.cwiseAbs().maxCoeff());
  EXPECT_LT((a * x - rhs).cwiseAbs().maxCoeff(), 1e-10 * rhs.cwiseAbs().maxCoeff());
  // A block of a larger matrix (outer stride > rows) and a single vector give the same to
  // roundoff (not bits: CHOLMOD's blocked solve rounds differently for other column counts).
  MatX wide(a.rows() + 5, 3);
  wide.topRows(a.rows()) = rhs.leftCols(3);
  MatX x3(a.rows(), 3);
  cholesky.solve(wide.topRows(a.rows()), x3);
  EXPECT_LT((x3 - x.leftCols(3)).cwiseAbs().maxCoeff(), 1e-12 * x.cwiseAbs().maxCoeff());
  EXPECT_LT((cholesky.solve(VecX(rhs.col(4))) - x.col(4)).cwiseAbs().maxCoeff(),
            1e-12 * x.col(4).cwiseAbs().maxCoeff());
}

TEST(SparseCholesky, SinglePrecisionSolveIsTheSolveToFloatRounding) {
  // A shift of 1e-3 makes the grid Laplacian's condition number about 1e4, so float rounding
  // (6e-8) of the factor and the substitutions leaves a relative error of about 1e-4 at most.
  RandomStream random = RandomStream(6).child("cholesky_single");
  const Eigen::SparseMatrix<double> a = grid_matrix(10, 1e-3, random);
  const Eigen::SparseMatrix<double> b = grid_matrix(10, 2.0, random);  // same pattern
  SparseCholesky cholesky;
  cholesky.analyze(upper_of(a));
  ASSERT_EQ(cholesky.factorize(upper_of(a)), CholeskyStatus::ok);
  EXPECT_FALSE(cholesky.has_single_precision_factor());
  cholesky.keep_single_precision_factor();
  ASSERT_TRUE(cholesky.has_single_precision_factor());
  VecX rhs(a.rows());
  for (Eigen::Index i = 0; i < rhs.size(); ++i) rhs[i] = random.normal();
  const VecX exact = cholesky.solve(rhs);
  VecX approximate(a.rows());
  cholesky.single_precision_solve(rhs, approximate);
  const double error = (approximate - exact).norm() / exact.norm();
  EXPECT_LT(error, 1e-4);
  EXPECT_GT(error, 1e-12);  // float: not the double solve under another name
  // A new factorisation drops the copy of the old one (it would be another matrix's inverse).
  ASSERT_EQ(cholesky.factorize(upper_of(b)), CholeskyStatus::ok);
  EXPECT_FALSE(cholesky.has_single_precision_factor());
  cholesky.keep_single_precision_factor();
  cholesky.single_precision_solve(rhs, approximate);
  EXPECT_LT((b * approximate - rhs).norm(), 1e-5 * rhs.norm());
}

TEST(SparseCholesky, InverseQuadraticFormEqualsTheDenseOne) {
  // Constraint-like rows: a few entries each, some sharing columns, one row repeated, so the
  // permuted scatter must add coincident entries and the form is only semidefinite.
  RandomStream random = RandomStream(5).child("cholesky_form");
  const Eigen::SparseMatrix<double> a = grid_matrix(9, 1e-3, random);
  SparseCholesky cholesky;
  cholesky.analyze(upper_of(a));
  ASSERT_EQ(cholesky.factorize(upper_of(a)), CholeskyStatus::ok);
  const Eigen::Index n = a.rows(), k = 12;
  std::vector<Eigen::Triplet<double>> t;
  for (Eigen::Index r = 0; r + 1 < k; ++r) {
    for (int e = 0; e < 4; ++e) {
      const auto col = static_cast<Eigen::Index>(random.uniform(0.0, static_cast<double>(n)));
      t.emplace_back(static_cast<int>(r), static_cast<int>(std::min(col, n - 1)), random.normal());
    }
  }
  for (int e = 0; e < 4; ++e) t.emplace_back(static_cast<int>(k - 1), t[e].col(), t[e].value());
  Eigen::SparseMatrix<double, Eigen::RowMajor> rows(k, n);
  rows.setFromTriplets(t.begin(), t.end());
  const MatX dense_rows = MatX(rows);
  const MatX expected = dense_rows * MatX(a).llt().solve(dense_rows.transpose());
  const MatX w = cholesky.inverse_quadratic_form(rows);
  EXPECT_LT((w - expected).cwiseAbs().maxCoeff(), 1e-10 * expected.cwiseAbs().maxCoeff());
  EXPECT_EQ(w, w.transpose());
  EXPECT_EQ(
      cholesky.inverse_quadratic_form(Eigen::SparseMatrix<double, Eigen::RowMajor>(0, n)).size(),
      0);
}

TEST(SparseCholesky, RefactorisesNewValuesOnTheAnalysedPattern) {
  RandomStream random = RandomStream(4).child("cholesky_refactor");
  const Eigen::SparseMatrix<double> a = grid_matrix(8, 0.1, random);
  const Eigen::SparseMatrix<double> b = grid_matrix(8, 2.0, random);  // same pattern
  SparseCholesky cholesky;
  cholesky.analyze(upper_of(a));
  VecX rhs(a.rows());
  for (Eigen::Index i = 0; i < rhs.size(); ++i) rhs[i] = random.normal();
  for (const auto* m : {&a, &b, &a}) {
    ASSERT_EQ(cholesky.factorize(upper_of(*m)), CholeskyStatus::ok);
    EXPECT_LT((*m * cholesky.solve(rhs) - rhs).norm(), 1e-12 * rhs.norm());
  }
}

TEST(SparseCholesky, ReportsAnIndefiniteMatrix) {
  RandomStream random = RandomStream(4).child("cholesky_indefinite");
  const Eigen::SparseMatrix<double> a = grid_matrix(6, -1.0, random);  // λ_min(Laplacian) < 1
  SparseCholesky cholesky;
  cholesky.analyze(upper_of(a));
  EXPECT_EQ(cholesky.factorize(upper_of(a)), CholeskyStatus::not_positive_definite);
  EXPECT_EQ(cholesky.status(), CholeskyStatus::not_positive_definite);
  EXPECT_LT(cholesky.failed_column(), cholesky.size());
  // The same object recovers on a definite matrix of that pattern.
  EXPECT_EQ(cholesky.factorize(upper_of(grid_matrix(6, 1.0, random))), CholeskyStatus::ok);
}

TEST(SparseCholesky, ReportsNonFiniteValues) {
  RandomStream random = RandomStream(4).child("cholesky_nan");
  SparseUpper a = upper_of(grid_matrix(4, 1.0, random));
  SparseCholesky cholesky;
  cholesky.analyze(a);
  a.valuePtr()[5] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(cholesky.factorize(a), CholeskyStatus::not_finite);
}

// Issue 2's check, kept with the solver that depends on it: CHOLMOD's dgemm_ must come from
// OpenBLAS (the reference BLAS is several times slower in a supernodal factorisation), and
// OpenBLAS must run on one thread (determinism, and our parallelism is over components).
TEST(SparseCholeskyBlas, DgemmIsServedBySingleThreadedOpenBlas) {
  const SparseCholesky cholesky;  // configures the BLAS
  const std::string library = blas_library_path();
  EXPECT_NE(library.find("openblas"), std::string::npos) << "dgemm_ is served by " << library;
  EXPECT_EQ(blas_thread_count(), 1);
  std::cout << "dgemm_ is served by " << library << "\n";
}

}  // namespace
}  // namespace filosim
