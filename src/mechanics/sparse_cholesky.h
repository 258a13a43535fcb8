#pragma once
// Sparse Cholesky factorisation of a symmetric positive definite matrix through CHOLMOD
// (supernodal, BLAS = single-threaded OpenBLAS, see sparse_cholesky_blas.h). The pattern is
// analysed once (fill-reducing ordering, supernodes); each step only refactorises the values
// (docs/architecture.md, "Speed by design"). The paper used Pardiso for the same job (Sect. 2.3).
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

#include "common/types.h"

namespace filosim {

/// The upper triangle (diagonal included) of a symmetric matrix, compressed column storage,
/// row indices sorted within each column (Eigen's makeCompressed() order).
using SparseUpper = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

enum class CholeskyStatus {
  ok,
  not_positive_definite,  ///< a pivot was <= 0; failed_column() names it
  not_finite,             ///< NaN or Inf among the matrix values
  not_factorized,         ///< factorize() was not called since analyze()
};

const char* to_string(CholeskyStatus s);

class SparseCholesky {
 public:
  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  /// Symbolic analysis of the pattern of `upper` (square). Throws NumericalError if CHOLMOD
  /// fails (out of memory, bad input). Values are not read.
  void analyze(const SparseUpper& upper);

  /// Numeric factorisation of a matrix with the analysed pattern (same nonzero count and
  /// structure; checked in debug builds).
  CholeskyStatus factorize(const SparseUpper& upper);

  CholeskyStatus status() const { return status_; }
  /// The column (in the permuted order) where factorisation stopped; size() when it did not.
  Eigen::Index failed_column() const;
  Eigen::Index size() const { return size_; }

  /// out = A⁻¹ rhs for an size() × k block (k >= 1). Needs status() == ok. Not safe to call
  /// concurrently on the same object (CHOLMOD reuses workspace); distinct objects are.
  void solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const;
  VecX solve(const VecX& rhs) const;

  /// Keeps a float copy of this factor for single_precision_solve() (until the next
  /// factorize()). Needs status() == ok.
  void keep_single_precision_factor();
  bool has_single_precision_factor() const;
  /// out ≈ A⁻¹ rhs for one right-hand side, with the factor and the substitutions in float:
  /// half the memory traffic of solve(), which streams L twice, and twice the SIMD width; its
  /// relative error is about cond(A) times float's rounding (6e-8). For a preconditioner, not
  /// where A⁻¹ itself is wanted. Same concurrency rule as solve().
  void single_precision_solve(const Eigen::Ref<const VecX>& rhs, Eigen::Ref<VecX> out) const;

  /// B A⁻¹ Bᵀ (k × k) for sparse rows B (k × size()). With the supernodal factor P A Pᵀ = L Lᵀ
  /// this is Yᵀ Y with Y = L⁻¹ P Bᵀ: one triangular substitution instead of two, and exactly
  /// symmetric. Same concurrency rule as solve().
  MatX inverse_quadratic_form(const Eigen::SparseMatrix<double, Eigen::RowMajor>& rows) const;

  /// What the analysis chose: "amd", "metis", "nesdis", ... and whether it is supernodal.
  std::string ordering() const;
  bool is_supernodal() const;
  /// Nonzeros of L (the analysed pattern, amalgamation zeros included).
  double factor_nonzeros() const;

 private:
  struct Cholmod;
  /// cholmod_solve2 of `system` (CHOLMOD_A, CHOLMOD_L, ...) into the reused solution buffer.
  const double* substitute(int system, const Eigen::Ref<const MatX>& rhs) const;

  std::unique_ptr<Cholmod> cholmod_;
  Eigen::Index size_ = 0;
  Eigen::Index nonzeros_ = 0;
  std::vector<int> inverse_permutation_;  ///< of the analysis' fill-reducing order
  CholeskyStatus status_ = CholeskyStatus::not_factorized;
};

}  // namespace filosim
