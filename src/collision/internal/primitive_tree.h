#pragma once
// One btDbvt over a component's primitives (leaf data = primitive index), refitted bottom-up
// every step as btSoftBody does (docs/architecture.md, "Collision": a standalone tree refits 10k
// leaves in ~0.4 ms where a btCollisionWorld of 10k moving objects spends 10–18 ms in
// updateAabbs). The topology is built once from the first volumes and never changes: refitting
// only recomputes each node's box from its children, so pairs are never missed, and the tree
// stays good as long as the shape deforms rather than shuffles.
#include <cstdint>
#include <vector>

#include <BulletCollision/BroadphaseCollision/btDbvt.h>

namespace filosim {

class PrimitiveTree {
 public:
  PrimitiveTree() = default;
  PrimitiveTree(const PrimitiveTree&) = delete;
  PrimitiveTree& operator=(const PrimitiveTree&) = delete;

  /// Builds the tree over volumes[i] for primitive i (top-down, for a balanced tree).
  void build(const std::vector<btDbvtVolume>& volumes);

  /// New leaf volumes, one per primitive in build order; internal nodes are merged bottom-up.
  template <class VolumeOf>  // btDbvtVolume(int primitive)
  void refit(const VolumeOf& volume_of) {
    for (std::size_t i = 0; i < leaves_.size(); ++i) {
      leaves_[i]->volume = volume_of(static_cast<int>(i));
    }
    for (btDbvtNode* n : internal_post_order_) {
      Merge(n->childs[0]->volume, n->childs[1]->volume, n->volume);
    }
  }

  const btDbvtNode* root() const { return tree_.m_root; }
  bool empty() const { return tree_.empty(); }
  int size() const { return static_cast<int>(leaves_.size()); }
  /// btDbvt's collideTT is a member that only uses its arguments; any tree can run it.
  btDbvt& dbvt() { return tree_; }
  const btDbvt& dbvt() const { return tree_; }

  static int primitive(const btDbvtNode* leaf) {
    return static_cast<int>(reinterpret_cast<std::intptr_t>(leaf->data));
  }

 private:
  btDbvt tree_;
  std::vector<btDbvtNode*> leaves_;               ///< by primitive index
  std::vector<btDbvtNode*> internal_post_order_;  ///< children before parents
};

/// The box of points expanded by `expand` on every side.
template <class Points>
btDbvtVolume expanded_box(const Points& points, double expand) {
  btVector3 lo(points[0].x(), points[0].y(), points[0].z()), hi = lo;
  for (const auto& p : points) {
    const btVector3 q(p.x(), p.y(), p.z());
    lo.setMin(q);
    hi.setMax(q);
  }
  const btVector3 e(expand, expand, expand);
  return btDbvtVolume::FromMM(lo - e, hi + e);
}

}  // namespace filosim
