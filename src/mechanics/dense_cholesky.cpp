#include "mechanics/dense_cholesky.h"

#include <limits>
#include <stdexcept>

#include "mechanics/sparse_cholesky_blas.h"

extern "C" {
// LAPACK (OpenBLAS implements it in C: no hidden length argument for the character).
void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info);
}

namespace filosim {

bool DenseCholesky::factorize(MatX a) {
  if (a.rows() != a.cols()) throw std::invalid_argument("DenseCholesky: the matrix is not square");
  if (a.rows() > std::numeric_limits<int>::max()) {
    throw std::invalid_argument("DenseCholesky: the matrix is too large for LAPACK");
  }
  use_single_threaded_blas();
  factor_ = std::move(a);
  const int n = static_cast<int>(factor_.rows());
  const int lda = static_cast<int>(factor_.outerStride());
  int info = 0;
  if (n > 0) dpotrf_("L", &n, factor_.data(), &lda, &info);
  return info == 0 && factor_.allFinite();
}

VecX DenseCholesky::solve(const VecX& b) const {
  const auto lower = factor_.triangularView<Eigen::Lower>();
  return lower.transpose().solve(lower.solve(b));
}

}  // namespace filosim
