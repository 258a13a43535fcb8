#pragma once
// Which pairs of the rigid world may collide: the scene's collision classes, as the FEM
// engine's proximity layer applies them (docs/scene-format.md, [effects] collisions), plus the
// pairs of one cell that already touch at rest (a filopodium's segments near its root against
// its own body's hull, neighbouring segments of a bent chain), which the FEM layer filters by
// its own rules and which here would start the run with a push.
//
// Every collision object carries its component id (user index: bodies 0…C−1, filopodia
// C…C+F−1, then obstacles, as collision/scene_proximity.h numbers them) and, for segments, the
// segment index (user index 2).
#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>

#include <set>
#include <utility>
#include <vector>

#include "scene/scene.h"

class btCollisionObject;

namespace filosim::rigid {

enum class Kind { body, chain, obstacle };

class PairFilter : public btOverlapFilterCallback {
 public:
  /// `kinds` and `cells` per component id (cell label, 0 for obstacles).
  PairFilter(const CollisionClasses& classes, std::vector<Kind> kinds, std::vector<int> cells);

  bool needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const override;
  /// Whether the classes allow the pair (touching-at-rest pairs aside).
  bool class_allows(const btCollisionObject& a, const btCollisionObject& b) const;
  /// The pair touched at rest: never collide.
  void exclude(btCollisionObject& a, btCollisionObject& b);
  int excluded_pairs() const { return static_cast<int>(excluded_.size()); }
  const std::set<std::pair<btCollisionObject*, btCollisionObject*>>& excluded() const {
    return excluded_;
  }

  /// body-body, body-filopodium, filopodium-filopodium, self or obstacle.
  std::string pair_class(int component_a, int component_b) const;
  Kind kind(int component) const { return kinds_[static_cast<std::size_t>(component)]; }
  int cell(int component) const { return cells_[static_cast<std::size_t>(component)]; }

 private:
  CollisionClasses classes_;
  std::vector<Kind> kinds_;
  std::vector<int> cells_;
  std::set<std::pair<btCollisionObject*, btCollisionObject*>> excluded_;
};

}  // namespace filosim::rigid
