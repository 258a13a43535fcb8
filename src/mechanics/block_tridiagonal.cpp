#include "mechanics/block_tridiagonal.h"

#include <algorithm>
#include <cassert>
#include <limits>

#include <Eigen/Cholesky>

namespace filosim {

void BlockTridiagonal::resize(Eigen::Index block_count) {
  diagonal_.assign(block_count, Mat6::Zero());
  lower_.assign(std::max<Eigen::Index>(block_count - 1, 0), Mat6::Zero());
}

void BlockTridiagonal::set_zero() {
  for (Mat6& b : diagonal_) b.setZero();
  for (Mat6& b : lower_) b.setZero();
}

bool BlockTridiagonal::all_finite() const {
  const auto finite = [](const Mat6& b) { return b.allFinite(); };
  return std::all_of(diagonal_.begin(), diagonal_.end(), finite) &&
         std::all_of(lower_.begin(), lower_.end(), finite);
}

MatX BlockTridiagonal::multiply(const Eigen::Ref<const MatX>& x) const {
  assert(x.rows() == size());
  MatX y(x.rows(), x.cols());
  const Eigen::Index n = block_count();
  for (Eigen::Index i = 0; i < n; ++i) {
    auto yi = y.middleRows(6 * i, 6);
    yi.noalias() = diagonal_[i] * x.middleRows(6 * i, 6);
    if (i > 0) yi.noalias() += lower_[i - 1] * x.middleRows(6 * (i - 1), 6);
    if (i + 1 < n) yi.noalias() += lower_[i].transpose() * x.middleRows(6 * (i + 1), 6);
  }
  return y;
}

MatX BlockTridiagonal::to_dense() const {
  MatX a = MatX::Zero(size(), size());
  for (Eigen::Index i = 0; i < block_count(); ++i) {
    a.block<6, 6>(6 * i, 6 * i) = diagonal_[i];
    if (i + 1 < block_count()) {
      a.block<6, 6>(6 * (i + 1), 6 * i) = lower_[i];
      a.block<6, 6>(6 * i, 6 * (i + 1)) = lower_[i].transpose();
    }
  }
  return a;
}

StepStatus BlockTridiagonalCholesky::factorize(const BlockTridiagonal& a) {
  const Eigen::Index n = a.block_count();
  diagonal_.resize(n);
  lower_.resize(std::max<Eigen::Index>(n - 1, 0));
  status_ = StepStatus::not_finite;
  if (!a.all_finite()) return status_;
  status_ = StepStatus::not_positive_definite;
  constexpr double pivot_floor = 64 * std::numeric_limits<double>::epsilon();
  for (Eigen::Index i = 0; i < n; ++i) {
    Mat6 schur = a.diagonal(i);
    if (i > 0) {
      // F_i = L_{i−1} C_{i−1}⁻ᵀ, i.e. F_iᵀ = C_{i−1}⁻¹ L_{i−1}ᵀ.
      Mat6 ft = a.lower(i - 1).transpose();
      diagonal_[i - 1].triangularView<Eigen::Lower>().solveInPlace(ft);
      lower_[i - 1] = ft.transpose();
      schur.noalias() -= ft.transpose() * ft;
    }
    const Eigen::LLT<Mat6> llt(schur);
    if (llt.info() != Eigen::Success) return status_;
    diagonal_[i] = llt.matrixL();
    const double scale = a.diagonal(i).diagonal().cwiseAbs().maxCoeff();
    if (!(diagonal_[i].diagonal().cwiseAbs2().minCoeff() > pivot_floor * scale)) return status_;
  }
  status_ = StepStatus::ok;
  return status_;
}

void BlockTridiagonalCholesky::solve_in_place(Eigen::Ref<MatX> b) const {
  assert(status_ == StepStatus::ok && b.rows() == size());
  const Eigen::Index n = block_count();
  // 𝓛 y = b, then 𝓛ᵀ x = y.
  for (Eigen::Index i = 0; i < n; ++i) {
    auto bi = b.middleRows(6 * i, 6);
    if (i > 0) bi.noalias() -= lower_[i - 1] * b.middleRows(6 * (i - 1), 6);
    diagonal_[i].triangularView<Eigen::Lower>().solveInPlace(bi);
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    auto bi = b.middleRows(6 * i, 6);
    if (i + 1 < n) bi.noalias() -= lower_[i].transpose() * b.middleRows(6 * (i + 1), 6);
    diagonal_[i].transpose().triangularView<Eigen::Upper>().solveInPlace(bi);
  }
}

MatX BlockTridiagonalCholesky::solve(const Eigen::Ref<const MatX>& b) const {
  MatX x = b;
  solve_in_place(x);
  return x;
}

MatX BlockTridiagonalCholesky::compliance(const SparseRowMatrix& rows) const {
  assert(status_ == StepStatus::ok && rows.cols() == size());
  const Eigen::Index k = rows.rows(), n = block_count();
  // Hᵀ's entries grouped by block, in block order: (block, row within block, column of Y, value).
  struct Entry {
    Eigen::Index block, local, column;
    double value;
  };
  std::vector<Entry> entries;
  entries.reserve(rows.nonZeros());
  for (Eigen::Index r = 0; r < k; ++r)
    for (SparseRowMatrix::InnerIterator it(rows, r); it; ++it)
      entries.push_back({it.col() / 6, it.col() % 6, r, it.value()});
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.block < b.block; });

  MatX w = MatX::Zero(k, k);
  if (entries.empty()) return w;
  MatX y = MatX::Zero(6, k), previous(6, k);
  auto next = entries.begin();
  for (Eigen::Index i = next->block; i < n; ++i) {
    // Y_i = C_i⁻¹ (Hᵀ_i − F_i Y_{i−1}).
    previous.swap(y);
    y.setZero();
    for (; next != entries.end() && next->block == i; ++next)
      y(next->local, next->column) += next->value;
    if (i > 0) y.noalias() -= lower_[i - 1] * previous;
    diagonal_[i].triangularView<Eigen::Lower>().solveInPlace(y);
    w.noalias() += y.transpose() * y;
  }
  return w;
}

}  // namespace filosim
