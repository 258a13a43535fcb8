#include "collision/internal/broadphase.h"

#include <algorithm>
#include <utility>

#include "collision/internal/bullet_types.h"

namespace filosim {
namespace {

// Leaf pairs of collideTT(tree of a, tree of b): the first leaf is always from a's tree.
class LeafPairs : public btDbvt::ICollide {
 public:
  LeafPairs(std::vector<PrimitivePair>& out, PrimitivePair pair) : out_(out), pair_(pair) {}

  /// Within one chain: neighbouring segments are no pair.
  void filter_neighbours(const CapsuleChain* chain) { neighbours_ = chain; }
  /// A chain against its own body: the root segment against the triangles around the root.
  void filter_root(const CapsuleChain* chain, bool chain_is_a) {
    root_ = chain;
    chain_is_a_ = chain_is_a;
  }

  void Process(const btDbvtNode* na, const btDbvtNode* nb) override {
    int pa = PrimitiveTree::primitive(na), pb = PrimitiveTree::primitive(nb);
    if (neighbours_) {
      if (pa > pb) std::swap(pa, pb);
      if (neighbours_->neighbours(pa, pb)) return;
    }
    if (root_ && (chain_is_a_ ? root_->root_filtered(pa, pb) : root_->root_filtered(pb, pa))) {
      return;
    }
    PrimitivePair c = pair_;
    c.primitive_a = pa;
    c.primitive_b = pb;
    out_.push_back(c);
  }

 private:
  std::vector<PrimitivePair>& out_;
  PrimitivePair pair_;
  const CapsuleChain* neighbours_ = nullptr;
  const CapsuleChain* root_ = nullptr;
  bool chain_is_a_ = false;
};

// Leaves of `tree` whose box reaches within `reach` of the plane (boxes are grown already).
void plane_candidates(const PrimitiveTree& tree, const Plane& plane, double reach,
                      PrimitivePair pair, std::vector<PrimitivePair>& out) {
  if (tree.empty()) return;
  std::vector<const btDbvtNode*> stack{tree.root()};
  const Vec3 abs_normal = plane.normal.cwiseAbs();
  while (!stack.empty()) {
    const btDbvtNode* n = stack.back();
    stack.pop_back();
    const double lowest =
        plane.height(from_bt(n->volume.Center())) - abs_normal.dot(from_bt(n->volume.Extents()));
    if (!(lowest < reach)) continue;
    if (n->isinternal()) {
      stack.push_back(n->childs[1]);
      stack.push_back(n->childs[0]);
      continue;
    }
    pair.primitive_a = PrimitiveTree::primitive(n);
    out.push_back(pair);
  }
}

void component_pair(ComponentList& comps, int a, int b, PairClass cls, double half_alarm_um,
                    btDbvt& scratch, std::vector<PrimitivePair>& out) {
  ProximityComponent& x = comps[a];
  ProximityComponent& y = comps[b];
  const PrimitivePair pair{a, -1, b, -1, cls};
  if (!x.tree.empty() && !y.tree.empty()) {
    LeafPairs leaves(out, pair);
    if (cls == PairClass::self && x.kind == ComponentKind::chain && x.chain->root_body() == b) {
      leaves.filter_root(x.chain.get(), true);
    } else if (cls == PairClass::self && y.kind == ComponentKind::chain &&
               y.chain->root_body() == a) {
      leaves.filter_root(y.chain.get(), false);
    }
    scratch.collideTTpersistentStack(x.tree.root(), y.tree.root(), leaves);
  }
  if (y.kind == ComponentKind::obstacle) {
    const auto& planes = y.obstacle->planes();
    const int first_plane = static_cast<int>(y.obstacle->pieces().size());
    for (std::size_t p = 0; p < planes.size(); ++p) {
      PrimitivePair plane_pair = pair;
      plane_pair.primitive_b = first_plane + static_cast<int>(p);
      plane_candidates(x.tree, planes[p], half_alarm_um, plane_pair, out);
    }
  }
}

// Component pairs (i < j) whose root boxes overlap, by sweeping their x extents, and every
// pairing with an obstacle that has planes (unbounded); sorted, so contacts come in one order.
// Left-out components are in none.
std::vector<std::pair<int, int>> overlapping_components(const ComponentList& comps,
                                                        std::span<const char> without) {
  struct Extent {
    double lo, hi;
    int id;
  };
  std::vector<Extent> boxes;
  std::vector<int> unbounded;
  for (int i = 0; i < static_cast<int>(comps.size()); ++i) {
    const ProximityComponent& c = comps[i];
    if (!c.active || left_out(without, i)) continue;
    if (c.obstacle && !c.obstacle->planes().empty()) unbounded.push_back(i);
    if (!c.tree.empty()) {
      boxes.push_back({c.tree.root()->volume.Mins().x(), c.tree.root()->volume.Maxs().x(), i});
    }
  }
  std::sort(boxes.begin(), boxes.end(),
            [](const Extent& a, const Extent& b) { return a.lo < b.lo; });
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const btDbvtVolume& vk = comps[boxes[k].id].tree.root()->volume;
    for (std::size_t m = k + 1; m < boxes.size() && boxes[m].lo <= boxes[k].hi; ++m) {
      if (Intersect(vk, comps[boxes[m].id].tree.root()->volume)) {
        pairs.emplace_back(std::min(boxes[k].id, boxes[m].id), std::max(boxes[k].id, boxes[m].id));
      }
    }
  }
  for (const int u : unbounded) {
    for (int i = 0; i < static_cast<int>(comps.size()); ++i) {
      if (i != u && comps[i].active && !left_out(without, i)) {
        pairs.emplace_back(std::min(i, u), std::max(i, u));
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace

void find_candidates(ComponentList& comps, const CollisionClasses& classes, double half_alarm_um,
                     std::span<const char> without, btDbvt& scratch,
                     std::vector<PrimitivePair>& out) {
  out.clear();
  const int n = static_cast<int>(comps.size());
  if (classes.self) {
    for (int i = 0; i < n; ++i) {
      ProximityComponent& x = comps[i];
      if (!x.active || x.kind != ComponentKind::chain || x.tree.empty() || left_out(without, i)) {
        continue;
      }
      LeafPairs leaves(out, PrimitivePair{i, -1, i, -1, PairClass::self});
      leaves.filter_neighbours(x.chain.get());
      scratch.collideTTpersistentStack(x.tree.root(), x.tree.root(), leaves);
    }
  }
  for (const auto& [i, j] : overlapping_components(comps, without)) {
    const auto cls = pair_class(comps[i], comps[j], false);
    if (!cls || !enabled(classes, *cls)) continue;
    if (comps[i].kind == ComponentKind::obstacle) {
      component_pair(comps, j, i, *cls, half_alarm_um, scratch, out);
    } else {
      component_pair(comps, i, j, *cls, half_alarm_um, scratch, out);
    }
  }
}

}  // namespace filosim
