#pragma once
// Symmetric block-tridiagonal matrices of 6×6 blocks (one beam chain's A = M + hD + h²K, two
// nodes per element) and their block Cholesky factorisation, the block Thomas algorithm of the
// paper (Sect. 2.3, ref. [21]): O(n) to factorise, O(n) per right-hand side to solve, and the
// compliance H A⁻¹ Hᵀ of a few constraint rows without any n×n inverse.
#include <vector>

#include <Eigen/SparseCore>

#include "common/types.h"
#include "mechanics/component.h"

namespace filosim {

/// A symmetric matrix of n×n blocks of 6×6: diagonal blocks D_i = A_ii and sub-diagonal blocks
/// L_i = A_{i+1,i} (the super-diagonal ones are L_iᵀ); every other block is zero.
class BlockTridiagonal {
 public:
  explicit BlockTridiagonal(Eigen::Index block_count = 0) { resize(block_count); }
  void resize(Eigen::Index block_count);  ///< to block_count blocks, all zero
  void set_zero();

  Eigen::Index block_count() const { return static_cast<Eigen::Index>(diagonal_.size()); }
  Eigen::Index size() const { return 6 * block_count(); }
  Mat6& diagonal(Eigen::Index i) { return diagonal_[i]; }
  const Mat6& diagonal(Eigen::Index i) const { return diagonal_[i]; }
  Mat6& lower(Eigen::Index i) { return lower_[i]; }  ///< A_{i+1,i}, i < block_count() − 1
  const Mat6& lower(Eigen::Index i) const { return lower_[i]; }

  bool all_finite() const;
  /// A x for x with size() rows, any number of columns.
  MatX multiply(const Eigen::Ref<const MatX>& x) const;
  MatX to_dense() const;

 private:
  std::vector<Mat6> diagonal_;
  std::vector<Mat6> lower_;
};

/// A = 𝓛𝓛ᵀ with 𝓛 block lower bidiagonal: diagonal blocks C_i (lower triangular) and
/// sub-diagonal blocks F_i, from C_i C_iᵀ = D_i − F_i F_iᵀ and F_i = L_{i−1} C_{i−1}⁻ᵀ.
class BlockTridiagonalCholesky {
 public:
  /// Factorises A. not_finite if A holds a NaN or Inf; not_positive_definite if a Schur
  /// complement D_i − F_i F_iᵀ is not positive definite, or is so close to singular that a pivot
  /// falls below 64 ε of its block's largest diagonal entry. The previous factorisation is lost.
  StepStatus factorize(const BlockTridiagonal& a);
  StepStatus status() const { return status_; }
  Eigen::Index block_count() const { return static_cast<Eigen::Index>(diagonal_.size()); }
  Eigen::Index size() const { return 6 * block_count(); }

  /// b ← A⁻¹ b for b with size() rows and any number of columns. Requires status() == ok.
  void solve_in_place(Eigen::Ref<MatX> b) const;
  MatX solve(const Eigen::Ref<const MatX>& b) const;

  /// W = H A⁻¹ Hᵀ (k × k, symmetric positive semidefinite) for rows H (k × size()), as YᵀY with
  /// Y = 𝓛⁻¹Hᵀ. Y's blocks vanish before the first block any row touches, so the cost is one
  /// forward sweep from there: O((n − first) k), no backward sweep, no inverse.
  MatX compliance(const SparseRowMatrix& rows) const;

 private:
  std::vector<Mat6> diagonal_;  // C_i
  std::vector<Mat6> lower_;     // F_{i+1}, stored at i
  StepStatus status_ = StepStatus::not_positive_definite;
};

}  // namespace filosim
