#include "mechanics/rest_compliance.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <span>
#include <stdexcept>

#include "common/error.h"

namespace filosim {

namespace {

// New nodes are solved in batches of this many (3 right-hand sides each): the dense blocks of
// one batch stay a few MB however many nodes the first contact step brings.
constexpr Eigen::Index batch_nodes = 64;

// Rows r, r+1, … of `rows` that have the same nodes as row r, at most `most`: a root's three
// position rows share their tetrahedron's nodes, its three orientation rows their ~35
// neighbourhood nodes.
Eigen::Index same_nodes_from(const NodeGroupedRows& rows, Eigen::Index r, Eigen::Index most) {
  const auto nodes = [&](Eigen::Index row) {
    return std::span(rows.node).subspan(
        static_cast<std::size_t>(rows.begin[row]),
        static_cast<std::size_t>(rows.begin[row + 1] - rows.begin[row]));
  };
  Eigen::Index n = 1;
  while (n < most && r + n < rows.rows() && std::ranges::equal(nodes(r + n), nodes(r))) ++n;
  return n;
}

// t_b += (c₀e₀ + c₁e₁) + c₂e₂ for the B rows of a bundle, entry by entry: one pass over a
// node's three columns of C serves all B rows. (restrict and the entries copied out: otherwise
// the compiler must assume that a store to T changes C or e, and the loop stays scalar.)
template <int B>
void add_node_columns(const double* __restrict c0, const double* __restrict c1,
                      const double* __restrict c2, Eigen::Index length,
                      const std::array<Vec3, 3>& entries, double* __restrict t0,
                      double* __restrict t1, double* __restrict t2) {
  const Vec3 e0 = entries[0], e1 = entries[1], e2 = entries[2];
  for (Eigen::Index i = 0; i < length; ++i) {
    const double x0 = c0[i], x1 = c1[i], x2 = c2[i];
    t0[i] += (x0 * e0[0] + x1 * e0[1]) + x2 * e0[2];
    if constexpr (B > 1) t1[i] += (x0 * e1[0] + x1 * e1[1]) + x2 * e1[2];
    if constexpr (B > 2) t2[i] += (x0 * e2[0] + x1 * e2[1]) + x2 * e2[2];
  }
}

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
  additions_.clear();
  blocks_.resize(0, 0);
}

void RestCompliance::rebuild(const std::vector<Eigen::Index>& nodes) {
  if (!ready()) throw std::logic_error("RestCompliance: restored before A0 was factorised");
  const std::vector<Eigen::Index> calls = std::move(additions_);
  std::ranges::fill(slot_, -1);
  node_.clear();
  additions_.clear();
  blocks_.resize(0, 0);
  std::size_t next = 0;
  for (const Eigen::Index count : calls) {
    if (count < 1 || next + static_cast<std::size_t>(count) > nodes.size()) {
      throw std::runtime_error("RestCompliance: the restored cache's calls do not match its nodes");
    }
    std::vector<Eigen::Index> added(nodes.begin() + static_cast<std::ptrdiff_t>(next),
                                    nodes.begin() + static_cast<std::ptrdiff_t>(next + count));
    for (const Eigen::Index node : added) {
      if (node < 0 || static_cast<std::size_t>(node) >= slot_.size() ||
          slot_[static_cast<std::size_t>(node)] != -1) {
        throw std::runtime_error("RestCompliance: the restored cache names a node twice or none");
      }
      slot_[static_cast<std::size_t>(node)] = -2;  // as quadratic_form marks them
    }
    add_nodes(added);
    next += static_cast<std::size_t>(count);
  }
  if (next != nodes.size()) {
    throw std::runtime_error("RestCompliance: the restored cache's calls do not match its nodes");
  }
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
  additions_.push_back(static_cast<Eigen::Index>(free_nodes.size()));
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

  // T = C Hᵀ over the cached DoFs, one pass over a node's three columns of C per group, then
  // W = H T, the lower triangle computed and mirrored so that W is exactly symmetric. Rows with
  // the same nodes are made together: C (9p² doubles, beyond the core's caches from p ≈ 120)
  // is then read once per node of a root's three rows instead of three times. Each entry of T
  // is summed in group order, ((c₀e₀ + c₁e₁) + c₂e₂) per group, whatever the bundle.
  const auto used = 3 * static_cast<Eigen::Index>(node_.size());
  t_.setZero(used, k);
  const Eigen::Index stride = blocks_.outerStride();
  bundle_begin_.clear();
  for (Eigen::Index r = 0; r < k;) {
    const Eigen::Index bundle = same_nodes_from(rows, r, 3);
    bundle_begin_.push_back(r);
    for (int j = 0; j < rows.begin[r + 1] - rows.begin[r]; ++j) {
      std::array<Vec3, 3> e{};
      std::array<double*, 3> t{};
      for (Eigen::Index b = 0; b < bundle; ++b) {
        e[static_cast<std::size_t>(b)] =
            rows.entry[static_cast<std::size_t>(rows.begin[r + b] + j)];
        t[static_cast<std::size_t>(b)] = t_.col(r + b).data();
      }
      const int slot =
          slot_[static_cast<std::size_t>(rows.node[static_cast<std::size_t>(rows.begin[r] + j)])];
      const double* const c0 = blocks_.data() + 3 * slot * stride;
      const double* const c1 = c0 + stride;
      const double* const c2 = c1 + stride;
      if (bundle == 3) {
        add_node_columns<3>(c0, c1, c2, used, e, t[0], t[1], t[2]);
      } else if (bundle == 2) {
        add_node_columns<2>(c0, c1, c2, used, e, t[0], t[1], t[2]);
      } else {
        add_node_columns<1>(c0, c1, c2, used, e, t[0], t[1], t[2]);
      }
    }
    r += bundle;
  }
  // W's entries by the same bundles: a node's three entries of T are read once for a bundle's
  // rows, each entry summed over its groups in order as before. The bundle holding r may
  // start before it; its rows above r are computed and dropped.
  bundle_begin_.push_back(k);
  MatX w(k, k);
  std::size_t first_bundle = 0;
  for (Eigen::Index r = 0; r < k; ++r) {
    while (bundle_begin_[first_bundle + 1] <= r) ++first_bundle;
    for (std::size_t q = first_bundle; q + 1 < bundle_begin_.size(); ++q) {
      const Eigen::Index s0 = bundle_begin_[q];
      const Eigen::Index bundle = bundle_begin_[q + 1] - s0;
      std::array<double, 3> sum{};
      for (int j = 0; j < rows.begin[s0 + 1] - rows.begin[s0]; ++j) {
        const int g = rows.begin[s0] + j;
        const Eigen::Index row = 3 * slot_[static_cast<std::size_t>(rows.node[g])];
        const Vec3 t = t_.block<3, 1>(row, r);
        for (Eigen::Index b = 0; b < bundle; ++b) {
          sum[static_cast<std::size_t>(b)] +=
              rows.entry[static_cast<std::size_t>(rows.begin[s0 + b] + j)].dot(t);
        }
      }
      for (Eigen::Index b = 0; b < bundle; ++b) {
        if (s0 + b < r) continue;
        w(s0 + b, r) = sum[static_cast<std::size_t>(b)];
        w(r, s0 + b) = sum[static_cast<std::size_t>(b)];
      }
    }
  }
  return w;
}

}  // namespace filosim
