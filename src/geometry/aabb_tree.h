#pragma once
// A static bounding-volume hierarchy over axis-aligned boxes: the broadphase of the geometry's
// own queries (point location in tet meshes, clearance between surfaces and capsule chains).
// Built once, top-down by median split; queries visit the indices of the boxes that overlap.
#include <Eigen/Geometry>
#include <vector>

#include "common/types.h"

namespace filosim {

using Box3 = Eigen::AlignedBox3d;

class AabbTree {
 public:
  AabbTree() = default;
  explicit AabbTree(const std::vector<Box3>& boxes);

  bool empty() const { return nodes_.empty(); }
  /// The union of all boxes (empty box for an empty tree).
  Box3 bounds() const { return nodes_.empty() ? Box3() : nodes_[0].box; }

  /// Calls visit(index) for every box that overlaps `box` (closed boxes: touching counts).
  template <class Visit>
  void query(const Box3& box, Visit&& visit) const {
    if (nodes_.empty()) return;
    int stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (!n.box.intersects(box)) continue;
      if (n.count > 0) {
        for (int i = n.first; i < n.first + n.count; ++i) {
          if (boxes_[items_[i]].intersects(box)) visit(items_[i]);
        }
      } else {
        stack[top++] = n.first;
        stack[top++] = n.first + 1;
      }
    }
  }

  /// Calls visit(i, j) for every pair of overlapping boxes, i from `a`, j from `b`.
  template <class Visit>
  friend void query_pairs(const AabbTree& a, const AabbTree& b, Visit&& visit) {
    if (a.nodes_.empty() || b.nodes_.empty()) return;
    std::vector<std::pair<int, int>> stack{{0, 0}};
    while (!stack.empty()) {
      const auto [ia, ib] = stack.back();
      stack.pop_back();
      const Node& na = a.nodes_[ia];
      const Node& nb = b.nodes_[ib];
      if (!na.box.intersects(nb.box)) continue;
      if (na.count > 0 && nb.count > 0) {
        for (int i = na.first; i < na.first + na.count; ++i) {
          for (int j = nb.first; j < nb.first + nb.count; ++j) {
            if (a.boxes_[a.items_[i]].intersects(b.boxes_[b.items_[j]])) {
              visit(a.items_[i], b.items_[j]);
            }
          }
        }
      } else if (nb.count > 0 || (na.count == 0 && na.box.volume() >= nb.box.volume())) {
        stack.push_back({na.first, ib});
        stack.push_back({na.first + 1, ib});
      } else {
        stack.push_back({ia, nb.first});
        stack.push_back({ia, nb.first + 1});
      }
    }
  }

 private:
  // An inner node has count == 0 and children first, first + 1; a leaf holds
  // items_[first, first + count).
  struct Node {
    Box3 box;
    int first = 0;
    int count = 0;
  };
  void build(int node, int begin, int end);

  std::vector<Box3> boxes_;
  std::vector<int> items_;
  std::vector<Node> nodes_;
};

/// The box of a set of points, grown by `margin` on every side.
Box3 bounding_box(std::initializer_list<Vec3> points, double margin = 0.0);

}  // namespace filosim
