#pragma once
// A dense Cholesky factorisation A = L Lᵀ by LAPACK's dpotrf, which OpenBLAS serves with
// kernels chosen for the CPU when it loads. It factors the active blocks of the projected
// Gauss-Seidel's subspace steps (pgs_subspace.h: up to a few thousand rows, ~180 on average in
// the two-cell paper scene), where Eigen's LLT, compiled for baseline SSE2, took 1.9 times as
// long (docs/performance.md). OpenBLAS runs single-threaded (sparse_cholesky_blas.h), so
// the factor does not depend on filosim's thread count; like CHOLMOD's, its last bits may
// depend on the CPU's kernel.
#include "common/types.h"

namespace filosim {

class DenseCholesky {
 public:
  /// Factorises `a` (symmetric; its lower triangle is read). False if it is not numerically
  /// positive definite or not finite; solve() is then not to be called.
  bool factorize(MatX a);
  /// A⁻¹ b for the matrix last factorised (b: its size).
  VecX solve(const VecX& b) const;

 private:
  MatX factor_;  ///< L in the lower triangle
};

}  // namespace filosim
