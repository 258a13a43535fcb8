#include "mechanics/sparse_cholesky.h"

#include <cholmod.h>

#include <cassert>
#include <cmath>
#include <mutex>
#include <sstream>
#include <vector>

#include "common/error.h"
#include "mechanics/sparse_cholesky_blas.h"

namespace filosim {

const char* to_string(CholeskyStatus s) {
  switch (s) {
    case CholeskyStatus::ok: return "ok";
    case CholeskyStatus::not_positive_definite: return "matrix not positive definite";
    case CholeskyStatus::not_finite: return "NaN or Inf in the matrix";
    case CholeskyStatus::not_factorized: return "not factorised";
  }
  return "?";
}

struct SparseCholesky::Cholmod {
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  // Workspace reused by cholmod_solve2 across calls.
  cholmod_dense* solution = nullptr;
  cholmod_dense* work_y = nullptr;
  cholmod_dense* work_e = nullptr;
  // single_precision_solve(): L's values in float and the workspace (the permuted vector,
  // then a gather buffer for the largest supernode's off-diagonal rows); solve()'s of one
  // right-hand side, the same in double.
  std::vector<float> values;
  std::vector<float> work;
  std::vector<double> work_double;

  Cholmod() {
    use_single_threaded_blas();
    cholmod_start(&common);
    common.supernodal = CHOLMOD_SUPERNODAL;
    // The fill-reducing ordering: AMD and METIS's nested dissection both, the one with the
    // smaller factor kept (CHOLMOD's default tries METIS only when AMD's factor costs many
    // flops per entry, which the paper bodies' does not). Nested dissection stores 17 and 23 %
    // fewer entries of L for the two-cell paper scene's bodies (0.92 and 0.96 M against 1.10
    // and 1.24 M, amalgamation zeros included), and each substitution streams L twice.
    common.nmethods = 2;
    common.method[0].ordering = CHOLMOD_AMD;
    common.method[1].ordering = CHOLMOD_METIS;
    common.quick_return_if_not_posdef = 1;
    common.print = 0;  // failures become statuses and exceptions, not stderr output
  }
  ~Cholmod() {
    cholmod_free_dense(&solution, &common);
    cholmod_free_dense(&work_y, &common);
    cholmod_free_dense(&work_e, &common);
    cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
  }
  Cholmod(const Cholmod&) = delete;
  Cholmod& operator=(const Cholmod&) = delete;

  void throw_on_error(const char* what) const {
    if (common.status >= CHOLMOD_OK) return;
    std::ostringstream msg;
    msg << "CHOLMOD " << what << " failed with status " << common.status;
    throw NumericalError(msg.str());
  }
};

namespace {

// A read-only CHOLMOD view of an Eigen upper triangle (CHOLMOD's API is not const-correct).
cholmod_sparse view(const SparseUpper& upper) {
  cholmod_sparse a{};
  a.nrow = static_cast<size_t>(upper.rows());
  a.ncol = static_cast<size_t>(upper.cols());
  a.nzmax = static_cast<size_t>(upper.nonZeros());
  a.p = const_cast<int*>(upper.outerIndexPtr());
  a.i = const_cast<int*>(upper.innerIndexPtr());
  a.x = const_cast<double*>(upper.valuePtr());
  a.stype = 1;  // symmetric, upper triangle stored
  a.itype = CHOLMOD_INT;
  a.xtype = CHOLMOD_REAL;
  a.dtype = CHOLMOD_DOUBLE;
  a.sorted = 1;
  a.packed = 1;
  return a;
}

}  // namespace

SparseCholesky::SparseCholesky() : cholmod_(std::make_unique<Cholmod>()) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

void SparseCholesky::analyze(const SparseUpper& upper) {
  if (upper.rows() != upper.cols() || !upper.isCompressed()) {
    throw NumericalError("SparseCholesky::analyze needs a square, compressed matrix");
  }
  serialize_openmp_regions_in_this_thread();
  cholmod_free_factor(&cholmod_->factor, &cholmod_->common);
  cholmod_sparse a = view(upper);
  {
    // METIS draws from one process-wide random state: analyses one at a time, so that each
    // gets the same ordering whatever else runs.
    static std::mutex analysis;
    const std::lock_guard<std::mutex> one_at_a_time(analysis);
    cholmod_->factor = cholmod_analyze(&a, &cholmod_->common);
  }
  cholmod_->throw_on_error("analysis");
  if (cholmod_->factor == nullptr) throw NumericalError("CHOLMOD analysis returned no factor");
  size_ = upper.rows();
  nonzeros_ = upper.nonZeros();
  cholmod_->work_double.assign(cholmod_->factor->n + cholmod_->factor->maxesize, 0.0);
  // The fill-reducing order is fixed by the analysis: P A Pᵀ = L Lᵀ moves row Perm[i] to i.
  const int* perm = static_cast<const int*>(cholmod_->factor->Perm);
  inverse_permutation_.assign(static_cast<std::size_t>(size_), 0);
  for (Eigen::Index i = 0; i < size_; ++i) {
    inverse_permutation_[static_cast<std::size_t>(perm[i])] = static_cast<int>(i);
  }
  status_ = CholeskyStatus::not_factorized;
}

CholeskyStatus SparseCholesky::factorize(const SparseUpper& upper) {
  assert(cholmod_->factor != nullptr && upper.rows() == size_ && upper.nonZeros() == nonzeros_);
  const double* values = upper.valuePtr();
  for (Eigen::Index k = 0; k < upper.nonZeros(); ++k) {
    if (!std::isfinite(values[k])) return status_ = CholeskyStatus::not_finite;
  }
  serialize_openmp_regions_in_this_thread();
  cholmod_sparse a = view(upper);
  cholmod_->values.clear();  // of the previous factor
  cholmod_factorize(&a, cholmod_->factor, &cholmod_->common);
  if (cholmod_->common.status == CHOLMOD_NOT_POSDEF) {
    return status_ = CholeskyStatus::not_positive_definite;
  }
  cholmod_->throw_on_error("factorisation");
  return status_ = CholeskyStatus::ok;
}

Eigen::Index SparseCholesky::failed_column() const {
  return cholmod_->factor == nullptr ? size_ : static_cast<Eigen::Index>(cholmod_->factor->minor);
}

namespace {

cholmod_dense dense_view(const Eigen::Ref<const MatX>& m) {
  cholmod_dense b{};
  b.nrow = static_cast<size_t>(m.rows());
  b.ncol = static_cast<size_t>(m.cols());
  b.d = static_cast<size_t>(m.outerStride());
  b.nzmax = b.d * b.ncol;
  b.x = const_cast<double*>(m.data());
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  return b;
}

// y ← L⁻ᵀ L⁻¹ y through L's supernodes (forward, then backward), as CHOLMOD's supernodal solve
// does, with L's values lx and y in T; gather holds f.maxesize entries.
template <class T>
void supernodal_substitution(const cholmod_factor& f, const T* lx, T* y, T* gather) {
  using Block =
      Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>, 0, Eigen::OuterStride<>>;
  using Vector = Eigen::Map<Eigen::Matrix<T, Eigen::Dynamic, 1>>;
  const int* super = static_cast<const int*>(f.super);
  const int* pi = static_cast<const int*>(f.pi);
  const int* px = static_cast<const int*>(f.px);
  const int* s = static_cast<const int*>(f.s);
  Vector g(gather, static_cast<Eigen::Index>(f.maxesize));
  const auto nsuper = static_cast<int>(f.nsuper);
  for (int k = 0; k < nsuper; ++k) {
    const int k1 = super[k], nscol = super[k + 1] - k1;
    const int nsrow = pi[k + 1] - pi[k], ne = nsrow - nscol;
    const int* rows = s + pi[k] + nscol;
    const Block l(lx + px[k], nsrow, nscol, Eigen::OuterStride<>(nsrow));
    Vector x1(y + k1, nscol);
    l.topRows(nscol).template triangularView<Eigen::Lower>().solveInPlace(x1);
    if (ne == 0) continue;
    g.head(ne).noalias() = l.bottomRows(ne) * x1;
    for (int i = 0; i < ne; ++i) y[rows[i]] -= g[i];
  }
  for (int k = nsuper - 1; k >= 0; --k) {
    const int k1 = super[k], nscol = super[k + 1] - k1;
    const int nsrow = pi[k + 1] - pi[k], ne = nsrow - nscol;
    const int* rows = s + pi[k] + nscol;
    const Block l(lx + px[k], nsrow, nscol, Eigen::OuterStride<>(nsrow));
    Vector x1(y + k1, nscol);
    if (ne > 0) {
      for (int i = 0; i < ne; ++i) g[i] = y[rows[i]];
      x1.noalias() -= l.bottomRows(ne).transpose() * g.head(ne);
    }
    l.topRows(nscol).template triangularView<Eigen::Lower>().transpose().solveInPlace(x1);
  }
}

}  // namespace

const double* SparseCholesky::substitute(int system, const Eigen::Ref<const MatX>& rhs) const {
  cholmod_dense b = dense_view(rhs);
  Cholmod& c = *cholmod_;
  serialize_openmp_regions_in_this_thread();
  cholmod_solve2(system, c.factor, &b, nullptr, &c.solution, nullptr, &c.work_y, &c.work_e,
                 &c.common);
  c.throw_on_error("solve");
  return static_cast<const double*>(c.solution->x);
}

void SparseCholesky::solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const {
  assert(status_ == CholeskyStatus::ok && rhs.rows() == size_ && out.rows() == size_ &&
         out.cols() == rhs.cols());
  if (rhs.cols() == 0) return;
  if (rhs.cols() == 1) {
    // One right-hand side by the substitution above: cholmod_solve2 makes two OpenBLAS calls
    // per supernode for it (dtrsv, dgemv), each taking a buffer from OpenBLAS's allocator
    // under a process-wide lock, on which the bodies' corrections side by side also wait. The
    // two-cell paper scene's first 30 frames, 4 alternating pairs: the response 0.90-0.93 of
    // its time through cholmod_solve2.
    const cholmod_factor& f = *cholmod_->factor;
    assert(f.is_super);  // forced by Cholmod()
    const int* perm = static_cast<const int*>(f.Perm);
    double* y = cholmod_->work_double.data();
    for (Eigen::Index i = 0; i < size_; ++i) y[i] = rhs(perm[i], 0);
    supernodal_substitution(f, static_cast<const double*>(f.x), y, y + size_);
    for (Eigen::Index i = 0; i < size_; ++i) out(perm[i], 0) = y[i];
    return;
  }
  const double* x = substitute(CHOLMOD_A, rhs);
  out = Eigen::Map<const MatX, 0, Eigen::OuterStride<>>(
      x, rhs.rows(), rhs.cols(),
      Eigen::OuterStride<>(static_cast<Eigen::Index>(cholmod_->solution->d)));
}

void SparseCholesky::keep_single_precision_factor() {
  assert(status_ == CholeskyStatus::ok && cholmod_->factor->is_super);
  const cholmod_factor& f = *cholmod_->factor;
  const double* x = static_cast<const double*>(f.x);
  cholmod_->values.assign(x, x + f.xsize);
  cholmod_->work.assign(f.n + f.maxesize, 0.0F);
}

bool SparseCholesky::has_single_precision_factor() const { return !cholmod_->values.empty(); }

void SparseCholesky::single_precision_solve(const Eigen::Ref<const VecX>& rhs,
                                            Eigen::Ref<VecX> out) const {
  assert(has_single_precision_factor() && rhs.size() == size_ && out.size() == size_);
  // x = Pᵀ L⁻ᵀ L⁻¹ P b with L and the vectors in float.
  const cholmod_factor& f = *cholmod_->factor;
  const int* perm = static_cast<const int*>(f.Perm);
  float* y = cholmod_->work.data();
  for (Eigen::Index i = 0; i < size_; ++i) y[i] = static_cast<float>(rhs[perm[i]]);
  supernodal_substitution(f, cholmod_->values.data(), y, y + size_);
  for (Eigen::Index i = 0; i < size_; ++i) out[perm[i]] = static_cast<double>(y[i]);
}

MatX SparseCholesky::inverse_quadratic_form(
    const Eigen::SparseMatrix<double, Eigen::RowMajor>& rows) const {
  assert(status_ == CholeskyStatus::ok && rows.cols() == size_);
  const Eigen::Index k = rows.rows();
  if (k == 0) return MatX(0, 0);
  // The analysis is forced supernodal (Cholmod()), and CHOLMOD's supernodal factors are LLᵀ.
  assert(cholmod_->factor->is_ll);
  MatX permuted = MatX::Zero(size_, k);  // P Bᵀ
  for (Eigen::Index r = 0; r < k; ++r) {
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, r); it; ++it) {
      permuted(inverse_permutation_[static_cast<std::size_t>(it.col())], r) += it.value();
    }
  }
  const double* y = substitute(CHOLMOD_L, permuted);
  const Eigen::Map<const MatX, 0, Eigen::OuterStride<>> y_map(
      y, size_, k, Eigen::OuterStride<>(static_cast<Eigen::Index>(cholmod_->solution->d)));
  MatX w = MatX::Zero(k, k);
  w.selfadjointView<Eigen::Lower>().rankUpdate(y_map.transpose());
  w.triangularView<Eigen::StrictlyUpper>() = w.transpose();
  return w;
}

VecX SparseCholesky::solve(const VecX& rhs) const {
  MatX out(rhs.size(), 1);
  solve(rhs, out);
  return out.col(0);
}

std::string SparseCholesky::ordering() const {
  if (cholmod_->factor == nullptr) return "none";
  switch (cholmod_->factor->ordering) {
    case CHOLMOD_NATURAL: return "natural";
    case CHOLMOD_GIVEN: return "given";
    case CHOLMOD_AMD: return "amd";
    case CHOLMOD_METIS: return "metis";
    case CHOLMOD_NESDIS: return "nesdis";
    case CHOLMOD_COLAMD: return "colamd";
    case CHOLMOD_POSTORDERED: return "postordered";
  }
  return "?";
}

bool SparseCholesky::is_supernodal() const {
  return cholmod_->factor != nullptr && cholmod_->factor->is_super;
}

double SparseCholesky::factor_nonzeros() const { return cholmod_->common.lnz; }

}  // namespace filosim
