#include "support/box_tree.h"

namespace filosim::test {

namespace {
constexpr int kLeafSize = 4;
}

BoxTree::BoxTree(const std::vector<Box>& items) : item_boxes_(items) {
  if (items.empty()) return;
  order_.resize(items.size());
  std::vector<Vec3> centres(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    order_[i] = static_cast<int>(i);
    centres[i] = 0.5 * (items[i].lo + items[i].hi);
  }
  nodes_.reserve(2 * items.size() / kLeafSize + 2);
  nodes_.emplace_back();
  build(0, 0, static_cast<int>(items.size()), centres);
}

// Splits at the median centre along the longest axis of the centres' extent.
void BoxTree::build(int node, int first, int count, const std::vector<Vec3>& centres) {
  Box box, spread;
  for (int k = first; k < first + count; ++k) {
    const int i = order_[static_cast<std::size_t>(k)];
    box.extend(item_boxes_[static_cast<std::size_t>(i)]);
    spread.extend(centres[static_cast<std::size_t>(i)]);
  }
  nodes_[static_cast<std::size_t>(node)].box = box;
  if (count <= kLeafSize) {
    nodes_[static_cast<std::size_t>(node)].first = first;
    nodes_[static_cast<std::size_t>(node)].count = count;
    return;
  }
  Eigen::Index axis = 0;
  (spread.hi - spread.lo).maxCoeff(&axis);
  const auto begin = order_.begin() + first;
  const auto middle = begin + count / 2;
  std::nth_element(begin, middle, begin + count, [&](int a, int b) {
    return centres[static_cast<std::size_t>(a)][axis] < centres[static_cast<std::size_t>(b)][axis];
  });
  const int children = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[static_cast<std::size_t>(node)].first = children;
  nodes_[static_cast<std::size_t>(node)].count = 0;
  build(children, first, count / 2, centres);
  build(children + 1, first + count / 2, count - count / 2, centres);
}

}  // namespace filosim::test
