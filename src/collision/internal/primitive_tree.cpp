#include "collision/internal/primitive_tree.h"

#include <cstdint>

namespace filosim {

void PrimitiveTree::build(const std::vector<btDbvtVolume>& volumes) {
  tree_.clear();
  leaves_.clear();
  internal_post_order_.clear();
  if (volumes.empty()) return;
  leaves_.resize(volumes.size());
  for (std::size_t i = 0; i < volumes.size(); ++i) {
    leaves_[i] = tree_.insert(volumes[i], reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
  }
  // optimizeTopDown keeps the leaf nodes and rebuilds the internal ones.
  tree_.optimizeTopDown();
  // Post-order without recursion: a reversed pre-order of (node, right, left) visits.
  std::vector<btDbvtNode*> stack{tree_.m_root};
  while (!stack.empty()) {
    btDbvtNode* n = stack.back();
    stack.pop_back();
    if (n->isleaf()) continue;
    internal_post_order_.push_back(n);
    stack.push_back(n->childs[0]);
    stack.push_back(n->childs[1]);
  }
  std::vector<btDbvtNode*>(internal_post_order_.rbegin(), internal_post_order_.rend())
      .swap(internal_post_order_);
}

}  // namespace filosim
