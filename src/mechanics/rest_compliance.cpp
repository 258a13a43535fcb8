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
  slot_.assign(static_cast<std::size_t>(rest_system.rows() / 3), -1);
  node_.clear();
  blocks_.resize(0, 0);
}

void RestCompliance::solve(const Eigen::Ref<const MatX>& rhs, Eigen::Ref<MatX> out) const {
  factor_.solve(rhs, out);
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

MatX RestCompliance::quadratic_form(const SparseRowMatrix& rows) {
  assert(ready() && rows.cols() == size());
  const Eigen::Index k = rows.rows();
  // The rows' entries by cached DoF (3 slot + axis), adding the nodes not cached yet.
  std::vector<Eigen::Index> fresh;
  for (Eigen::Index r = 0; r < k; ++r) {
    for (SparseRowMatrix::InnerIterator it(rows, r); it; ++it) {
      const auto node = static_cast<std::size_t>(it.col() / 3);
      if (slot_[node] == -1) {
        slot_[node] = -2;  // marked: added below, once
        fresh.push_back(static_cast<Eigen::Index>(node));
      }
    }
  }
  add_nodes(fresh);
  std::vector<int> begin(static_cast<std::size_t>(k) + 1, 0);
  std::vector<Eigen::Index> dof;
  std::vector<double> value;
  for (Eigen::Index r = 0; r < k; ++r) {
    for (SparseRowMatrix::InnerIterator it(rows, r); it; ++it) {
      dof.push_back(3 * slot_[static_cast<std::size_t>(it.col() / 3)] + it.col() % 3);
      value.push_back(it.value());
    }
    begin[static_cast<std::size_t>(r) + 1] = static_cast<int>(dof.size());
  }

  // T = C Hᵀ over the cached DoFs, then W = H T, lower triangle mirrored.
  const auto used = 3 * static_cast<Eigen::Index>(node_.size());
  MatX t = MatX::Zero(used, k);
  for (Eigen::Index r = 0; r < k; ++r) {
    const int end = begin[static_cast<std::size_t>(r) + 1];
    for (int e = begin[static_cast<std::size_t>(r)]; e < end;) {
      // A node's entries in a row are consecutive (its columns ascend): taken together they are
      // one product with the node's three columns of C, which reads and writes T's column once
      // instead of once per entry.
      const Eigen::Index node_dof = dof[static_cast<std::size_t>(e)] / 3 * 3;
      Vec3 entry = Vec3::Zero();
      for (; e < end && dof[static_cast<std::size_t>(e)] / 3 * 3 == node_dof; ++e) {
        entry[dof[static_cast<std::size_t>(e)] - node_dof] += value[static_cast<std::size_t>(e)];
      }
      t.col(r).noalias() += blocks_.block(0, node_dof, used, 3) * entry;
    }
  }
  MatX w(k, k);
  for (Eigen::Index r = 0; r < k; ++r) {
    for (Eigen::Index s = r; s < k; ++s) {
      double sum = 0.0;
      for (int e = begin[static_cast<std::size_t>(s)]; e < begin[static_cast<std::size_t>(s) + 1];
           ++e) {
        sum += value[static_cast<std::size_t>(e)] * t(dof[static_cast<std::size_t>(e)], r);
      }
      w(s, r) = sum;
      w(r, s) = sum;
    }
  }
  return w;
}

}  // namespace filosim
