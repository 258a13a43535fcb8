#include "mechanics/tet_block_pattern.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cassert>
#include <tuple>

namespace filosim {

namespace {

struct Entry {
  int row, col, contribution;
  bool operator<(const Entry& o) const {
    return std::tie(row, col, contribution) < std::tie(o.row, o.col, o.contribution);
  }
};

}  // namespace

TetBlockPattern::TetBlockPattern(const Mat4Xi& tets, Eigen::Index node_count) {
  std::vector<Entry> entries;
  entries.reserve(static_cast<size_t>(tets.cols()) * 16);
  for (Eigen::Index e = 0; e < tets.cols(); ++e) {
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        assert(tets(a, e) >= 0 && tets(a, e) < node_count);
        entries.push_back({tets(a, e), tets(b, e), static_cast<int>(16 * e + 4 * a + b)});
      }
    }
  }
  std::sort(entries.begin(), entries.end());
  row_begin_.assign(static_cast<size_t>(node_count) + 1, 0);
  diagonal_.assign(static_cast<size_t>(node_count), -1);
  contributions_.reserve(entries.size());
  for (size_t k = 0; k < entries.size(); ++k) {
    const Entry& en = entries[k];
    if (k == 0 || en.row != entries[k - 1].row || en.col != entries[k - 1].col) {
      if (en.row == en.col)
        diagonal_[static_cast<size_t>(en.row)] = static_cast<int>(column_.size());
      column_.push_back(en.col);
      contribution_begin_.push_back(static_cast<int>(contributions_.size()));
      ++row_begin_[static_cast<size_t>(en.row) + 1];
    }
    contributions_.push_back(en.contribution);
  }
  contribution_begin_.push_back(static_cast<int>(contributions_.size()));
  for (size_t i = 0; i + 1 < row_begin_.size(); ++i) row_begin_[i + 1] += row_begin_[i];
  mirror_.resize(column_.size());
  for (Eigen::Index i = 0; i < node_count; ++i) {
    for (int k = row_begin(i); k < row_begin(i + 1); ++k) {
      const Eigen::Index j = column(k);
      const auto first = column_.begin() + row_begin(j), last = column_.begin() + row_begin(j + 1);
      const auto at = std::lower_bound(first, last, static_cast<int>(i));
      assert(at != last && *at == i);
      mirror_[static_cast<size_t>(k)] = static_cast<int>(at - column_.begin());
    }
  }
}

void TetBlockPattern::assemble(const std::vector<TetRestData>& rest,
                               const std::vector<Mat34>& rotated_gradients,
                               const LameParameters& lame, std::vector<Mat3>& blocks) const {
  blocks.resize(column_.size());
  // The upper blocks (column >= row) summed, then each lower one as its mirror's transpose.
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, node_count()),
                    [&](const tbb::blocked_range<Eigen::Index>& range) {
                      for (Eigen::Index i = range.begin(); i != range.end(); ++i) {
                        // Columns ascend, so the upper blocks start at the diagonal (a node
                        // in no tetrahedron has no blocks at all).
                        const int upper = diagonal(i) >= 0 ? diagonal(i) : row_begin(i + 1);
                        for (int k = upper; k < row_begin(i + 1); ++k) {
                          Mat3 sum = Mat3::Zero();
                          for (int c = contribution_begin_[static_cast<size_t>(k)];
                               c < contribution_begin_[static_cast<size_t>(k) + 1]; ++c) {
                            const int code = contributions_[static_cast<size_t>(c)];
                            const auto e = static_cast<size_t>(code / 16);
                            sum += tet_stiffness_block(rotated_gradients[e], rest[e].volume_um3,
                                                       lame, (code / 4) % 4, code % 4);
                          }
                          blocks[static_cast<size_t>(k)] = sum;
                        }
                      }
                    });
  tbb::parallel_for(
      tbb::blocked_range<Eigen::Index>(0, node_count()),
      [&](const tbb::blocked_range<Eigen::Index>& range) {
        for (Eigen::Index i = range.begin(); i != range.end(); ++i) {
          const int upper = diagonal(i) >= 0 ? diagonal(i) : row_begin(i + 1);
          for (int k = row_begin(i); k < upper; ++k) {
            blocks[static_cast<size_t>(k)] =
                blocks[static_cast<size_t>(mirror_[static_cast<size_t>(k)])].transpose();
          }
        }
      });
}

Eigen::SparseMatrix<double> TetBlockPattern::to_sparse(const std::vector<Mat3>& blocks) const {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(9 * blocks.size());
  for (Eigen::Index i = 0; i < node_count(); ++i) {
    for (int k = row_begin(i); k < row_begin(i + 1); ++k) {
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          triplets.emplace_back(static_cast<int>(3 * i + r), 3 * column(k) + c,
                                blocks[static_cast<size_t>(k)](r, c));
        }
      }
    }
  }
  const auto n = static_cast<int>(3 * node_count());
  Eigen::SparseMatrix<double> k(n, n);
  k.setFromTriplets(triplets.begin(), triplets.end());
  return k;
}

}  // namespace filosim
