#include "mechanics/tet_system_matrix.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cassert>

namespace filosim {

TetSystemMatrix::TetSystemMatrix(const TetBlockPattern& pattern,
                                 const std::vector<Eigen::Index>& free_index) {
  Eigen::Index free_count = 0;
  for (const Eigen::Index f : free_index) free_count += f >= 0 ? 1 : 0;
  const auto n = static_cast<int>(3 * free_count);
  upper_.resize(n, n);
  // Column 3 f_j + c holds A(3 f_i + r, 3 f_j + c) = K(3 j + c, 3 i + r) for free i <= j: the
  // blocks of node row j (columns ascending, so the rows come out sorted), transposed.
  Eigen::VectorXi per_column = Eigen::VectorXi::Zero(n);
  for (Eigen::Index j = 0; j < pattern.node_count(); ++j) {
    const Eigen::Index fj = free_index[static_cast<size_t>(j)];
    if (fj < 0) continue;
    for (int k = pattern.row_begin(j); k < pattern.row_begin(j + 1); ++k) {
      const int i = pattern.column(k);
      if (i > j || free_index[static_cast<size_t>(i)] < 0) continue;
      for (int c = 0; c < 3; ++c) per_column[3 * fj + c] += i < j ? 3 : c + 1;
    }
  }
  upper_.reserve(per_column);
  for (Eigen::Index j = 0; j < pattern.node_count(); ++j) {
    const Eigen::Index fj = free_index[static_cast<size_t>(j)];
    if (fj < 0) continue;
    for (int c = 0; c < 3; ++c) {
      for (int k = pattern.row_begin(j); k < pattern.row_begin(j + 1); ++k) {
        const int i = pattern.column(k);
        const Eigen::Index fi = free_index[static_cast<size_t>(i)];
        if (i > j || fi < 0) continue;
        for (int r = 0; r < (i < j ? 3 : c + 1); ++r) {
          upper_.insert(static_cast<int>(3 * fi + r), static_cast<int>(3 * fj + c)) = 0.0;
          source_.push_back(9 * k + 3 * r + c);  // entry (c, r) of the column-major block
          mass_node_.push_back(i == j && r == c ? static_cast<int>(j) : -1);
        }
      }
    }
  }
  upper_.makeCompressed();
  assert(static_cast<size_t>(upper_.nonZeros()) == source_.size());
}

void TetSystemMatrix::fill(const std::vector<Mat3>& blocks, const VecX& masses, double alpha,
                           double beta) {
  double* values = upper_.valuePtr();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, source_.size()),
                    [&](const tbb::blocked_range<size_t>& range) {
                      for (size_t k = range.begin(); k != range.end(); ++k) {
                        const int s = source_[k];
                        double v = beta * blocks[static_cast<size_t>(s / 9)].data()[s % 9];
                        if (mass_node_[k] >= 0) v += alpha * masses[mass_node_[k]];
                        values[k] = v;
                      }
                    });
}

}  // namespace filosim
