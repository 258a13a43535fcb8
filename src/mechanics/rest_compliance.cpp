#include "mechanics/rest_compliance.h"

#include <algorithm>
#include <cassert>

#include "common/error.h"

namespace filosim {

namespace {

// New nodes are solved in batches of this many (3 right-hand sides each): the dense blocks of
// one batch stay a few MB however many nodes the first contact step brings.
constexpr Eigen::Index batch_nodes = 64;

}  // namespace

void RestCompliance::factorize(const SparseUpper& rest_system) {
  factor_.analyze(rest_system);
  const CholeskyStatus status = factor_.factorize(rest_system);
  if (status != CholeskyStatus::ok) {
    throw NumericalError(std::string("the rest system matrix of a body cannot be factorised: ") +
                         to_string(status));
  }
  factor_.keep_single_precision_factor();
  slot_.assign(static_cast<std::size_t>(rest_system.rows() / 3), -1);
  node_.clear();
  blocks_.resize(0, 0);
}

void RestCompliance::solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const {
  factor_.solve(rhs, out);
}

void RestCompliance::approximate_solve(const Eigen::Ref<const VecX>& rhs,
                                       Eigen::Ref<VecX> out) const {
  factor_.single_precision_solve(rhs, out);
}

void RestCompliance::add_nodes(const std::vector<Eigen::Index>& free_nodes) {
  if (free_nodes.empty()) return;
  const auto needed = 3 * static_cast<Eigen::Index>(node_.size() + free_nodes.size());
  if (needed > blocks_.rows()) {
    // The side grows by a quarter (the memory by about half): doubling the side would quadruple
    // a matrix that is already the body's largest.
    const Eigen::Index capacity = std::max<Eigen::Index>(needed, blocks_.rows() * 5 / 4 + 192);
    MatX grown(capacity, capacity);
    const auto used = 3 * static_cast<Eigen::Index>(node_.size());
    grown.topLeftCorner(used, used) = blocks_.topLeftCorner(used, used);
    blocks_.swap(grown);
  }
  const Eigen::Index n = size();
  for (std::size_t first = 0; first < free_nodes.size(); first += batch_nodes) {
    const auto count =
        std::min<Eigen::Index>(batch_nodes, static_cast<Eigen::Index>(free_nodes.size() - first));
    MatX rhs = MatX::Zero(n, 3 * count);
    for (Eigen::Index j = 0; j < count; ++j) {
      const Eigen::Index node = free_nodes[first + static_cast<std::size_t>(j)];
      rhs.block(3 * node, 3 * j, 3, 3).setIdentity();
    }
    MatX columns(n, 3 * count);
    factor_.solve(rhs, columns);
    for (Eigen::Index j = 0; j < count; ++j) {
      const auto s = static_cast<Eigen::Index>(node_.size());
      const Eigen::Index node = free_nodes[first + static_cast<std::size_t>(j)];
      node_.push_back(node);
      slot_[static_cast<std::size_t>(node)] = static_cast<int>(s);
      // Each pair's block comes from the later slot's columns, and its mirror is its
      // transpose, so C stays exactly symmetric.
      for (Eigen::Index t = 0; t < s; ++t) {
        const Mat3 block = columns.block(3 * node_[static_cast<std::size_t>(t)], 3 * j, 3, 3);
        blocks_.block<3, 3>(3 * t, 3 * s) = block;
        blocks_.block<3, 3>(3 * s, 3 * t) = block.transpose();
      }
      const Mat3 own = columns.block(3 * node, 3 * j, 3, 3);
      blocks_.block<3, 3>(3 * s, 3 * s) = 0.5 * (own + own.transpose());
    }
  }
}

void NodeGroupedRows::clear() {
  begin.assign(1, 0);
  node.clear();
  entry.clear();
}

void NodeGroupedRows::add_row(const SparseRowMatrix& h, Eigen::Index r) {
  SparseRowMatrix::InnerIterator it(h, r);
  while (it) {
    const Eigen::Index n = it.col() / 3;
    Vec3 e = Vec3::Zero();
    for (; it && it.col() / 3 == n; ++it) e[it.col() % 3] += it.value();
    node.push_back(n);
    entry.push_back(e);
  }
  begin.push_back(static_cast<int>(node.size()));
}

MatX RestCompliance::quadratic_form(const SparseRowMatrix& rows) {
  assert(rows.cols() == size());
  NodeGroupedRows grouped;
  for (Eigen::Index r = 0; r < rows.rows(); ++r) grouped.add_row(rows, r);
  return quadratic_form(grouped);
}

MatX RestCompliance::quadratic_form(const NodeGroupedRows& rows) {
  assert(ready());
  const Eigen::Index k = rows.rows();
  // The nodes not cached yet, in the order the rows first touch them.
  fresh_.clear();
  for (const Eigen::Index node : rows.node) {
    assert(node >= 0 && static_cast<std::size_t>(node) < slot_.size());
    int& slot = slot_[static_cast<std::size_t>(node)];
    if (slot != -1) continue;
    slot = -2;  // marked: added below, once
    fresh_.push_back(node);
  }
  add_nodes(fresh_);

  // T = C Hᵀ over the cached DoFs, one product with a node's three columns of C per group,
  // then W = H T, the lower triangle computed and mirrored so that W is exactly symmetric.
  const auto used = 3 * static_cast<Eigen::Index>(node_.size());
  t_.setZero(used, k);
  for (Eigen::Index r = 0; r < k; ++r) {
    for (int g = rows.begin[r]; g < rows.begin[r + 1]; ++g) {
      const Eigen::Index column = 3 * slot_[static_cast<std::size_t>(rows.node[g])];
      t_.col(r).noalias() += blocks_.middleCols<3>(column).topRows(used) * rows.entry[g];
    }
  }
  MatX w(k, k);
  for (Eigen::Index r = 0; r < k; ++r) {
    for (Eigen::Index s = r; s < k; ++s) {
      double sum = 0.0;
      for (int g = rows.begin[s]; g < rows.begin[s + 1]; ++g) {
        const Eigen::Index row = 3 * slot_[static_cast<std::size_t>(rows.node[g])];
        sum += rows.entry[g].dot(t_.block<3, 1>(row, r));
      }
      w(s, r) = sum;
      w(r, s) = sum;
    }
  }
  return w;
}

}  // namespace filosim
