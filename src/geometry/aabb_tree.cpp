#include "geometry/aabb_tree.h"

#include <algorithm>

namespace filosim {
namespace {
constexpr int kLeafSize = 4;
}

AabbTree::AabbTree(const std::vector<Box3>& boxes) : boxes_(boxes) {
  if (boxes_.empty()) return;
  items_.resize(boxes_.size());
  for (std::size_t i = 0; i < items_.size(); ++i) items_[i] = static_cast<int>(i);
  nodes_.reserve(2 * boxes_.size());
  nodes_.emplace_back();
  build(0, 0, static_cast<int>(items_.size()));
}

// Builds the subtree of items_[begin, end) at nodes_[node]. The split is at the median of box
// centres along their longest spread, ties broken by index, so the tree (and the order in
// which queries visit boxes) depends only on the boxes.
void AabbTree::build(int node, int begin, int end) {
  Box3 box;
  Box3 centres;
  for (int i = begin; i < end; ++i) {
    box.extend(boxes_[items_[i]]);
    centres.extend(Vec3(boxes_[items_[i]].center()));
  }
  nodes_[node].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  int axis = 0;
  centres.sizes().maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(items_.begin() + begin, items_.begin() + mid, items_.begin() + end,
                   [&](int a, int b) {
                     const double ca = boxes_[a].center()[axis], cb = boxes_[b].center()[axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  const int children = static_cast<int>(nodes_.size());
  nodes_[node].first = children;
  nodes_[node].count = 0;
  nodes_.emplace_back();
  nodes_.emplace_back();
  build(children, begin, mid);
  build(children + 1, mid, end);
}

Box3 bounding_box(std::initializer_list<Vec3> points, double margin) {
  Box3 box;
  for (const Vec3& p : points) box.extend(p);
  box.min().array() -= margin;
  box.max().array() += margin;
  return box;
}

}  // namespace filosim
