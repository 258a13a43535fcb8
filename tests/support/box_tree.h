#pragma once
// A bounding-box hierarchy over indexed items, for the interpenetration audit's queries
// (nearest triangle, tetrahedra holding a point, triangles overlapping a box). The audit keeps
// its own tree rather than the collision module's Bullet trees, so that it shares no code with
// the detection it checks.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "common/types.h"

namespace filosim::test {

/// An axis-aligned box [lo, hi]; empty when lo > hi.
struct Box {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  Box inflated(double margin) const { return {lo.array() - margin, hi.array() + margin}; }
  bool overlaps(const Box& b) const {
    return (lo.array() <= b.hi.array()).all() && (b.lo.array() <= hi.array()).all();
  }
  bool contains(const Vec3& p) const {
    return (lo.array() <= p.array()).all() && (p.array() <= hi.array()).all();
  }
  /// Euclidean distance between the boxes (0 where they overlap): a lower bound of the
  /// distance between anything inside them.
  double distance(const Box& b) const {
    const Vec3 gap = (b.lo - hi).cwiseMax(lo - b.hi).cwiseMax(0.0);
    return gap.norm();
  }
};

class BoxTree {
 public:
  BoxTree() = default;
  explicit BoxTree(const std::vector<Box>& items);

  bool empty() const { return nodes_.empty(); }
  const Box& bounds() const { return nodes_.front().box; }

  /// Calls leaf(i) for every item whose box overlaps `query`.
  template <class Leaf>
  void overlapping(const Box& query, Leaf&& leaf) const {
    descend([&](const Box& b) { return b.overlaps(query) ? 0.0 : kSkip; }, leaf, kSkip);
  }

  /// Branch and bound: visits subtrees in increasing lower_bound(box) order and calls leaf(i)
  /// for each item whose box's bound is below `cutoff` at that moment; leaf may lower cutoff
  /// (it is read through the reference after each call).
  template <class LowerBound, class Leaf>
  void nearest(LowerBound&& lower_bound, Leaf&& leaf, const double& cutoff) const {
    descend(lower_bound, leaf, cutoff);
  }

 private:
  static constexpr double kSkip = std::numeric_limits<double>::infinity();
  struct Node {
    Box box;
    int first = 0;  // leaves: range in order_; inner: children at first and first + 1
    int count = 0;  // items in a leaf; 0 for an inner node
  };

  void build(int node, int first, int count, const std::vector<Vec3>& centres);

  template <class LowerBound, class Leaf>
  void descend(LowerBound&& lower_bound, Leaf&& leaf, const double& cutoff) const {
    if (nodes_.empty()) return;
    std::vector<std::pair<double, int>> stack{{lower_bound(nodes_[0].box), 0}};
    while (!stack.empty()) {
      const auto [bound, index] = stack.back();
      stack.pop_back();
      if (!(bound < cutoff)) continue;
      const Node& n = nodes_[static_cast<std::size_t>(index)];
      if (n.count > 0) {
        for (int k = n.first; k < n.first + n.count; ++k) {
          if (lower_bound(
                  item_boxes_[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])]) <
              cutoff)
            leaf(order_[static_cast<std::size_t>(k)]);
        }
        continue;
      }
      std::array<std::pair<double, int>, 2> children{};
      for (int c = 0; c < 2; ++c) {
        children[static_cast<std::size_t>(c)] = {
            lower_bound(nodes_[static_cast<std::size_t>(n.first + c)].box), n.first + c};
      }
      // The nearer child is popped first.
      if (children[0].first < children[1].first) std::swap(children[0], children[1]);
      for (const auto& c : children) {
        if (c.first < cutoff) stack.push_back(c);
      }
    }
  }

  std::vector<Node> nodes_;
  std::vector<int> order_;
  std::vector<Box> item_boxes_;
};

}  // namespace filosim::test
