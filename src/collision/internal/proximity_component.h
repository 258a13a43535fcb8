#pragma once
// One component of the proximity layer (a body, a chain or an obstacle) with its tree, and the
// pair class of two components (docs/scene-format.md, [effects]).
#include <deque>
#include <memory>
#include <optional>
#include <span>

#include "collision/contact.h"
#include "collision/internal/capsule_chain.h"
#include "collision/internal/obstacle_set.h"
#include "collision/internal/primitive_tree.h"
#include "collision/internal/surface_component.h"
#include "collision/proximity_layer.h"

namespace filosim {

/// Built in place and never moved: its btDbvt holds raw pointers to its own nodes.
struct ProximityComponent {
  ProximityComponent() = default;
  ProximityComponent(const ProximityComponent&) = delete;
  ProximityComponent& operator=(const ProximityComponent&) = delete;

  ComponentKind kind = ComponentKind::body;
  int cell = -1;        ///< -1 for obstacles
  bool active = false;  ///< some enabled class involves it; inactive ones hold no primitives
  bool dirty = false;   ///< positions changed since the last refit
  std::unique_ptr<SurfaceComponent> body;
  std::unique_ptr<CapsuleChain> chain;
  std::unique_ptr<ObstacleSet> obstacle;
  PrimitiveTree tree;  ///< bodies: triangles; chains: segments; obstacles: non-plane pieces

  /// Leaf volume of primitive i, grown by half the alarm distance so that two primitives closer
  /// than the alarm distance have overlapping boxes.
  btDbvtVolume volume(int i, double half_alarm_um) const;
  int tree_primitive_count() const;
  /// Every primitive a pair can name: the tree's, and an obstacle's planes after its pieces.
  int primitive_count() const;
  void rebuild_tree(double half_alarm_um);
  void refit(double half_alarm_um);
};

/// Components by id; a deque, so adding one moves none of the others.
using ComponentList = std::deque<ProximityComponent>;

/// Whether a detection leaves the component out: `without[c]` nonzero (ids past its end: no).
inline bool left_out(std::span<const char> without, int component) {
  return static_cast<std::size_t>(component) < without.size() &&
         without[static_cast<std::size_t>(component)] != 0;
}

/// The class of pairs between x and y (which may be the same component), or none when no
/// class holds them (two obstacles, a body with itself or with its own cell's body).
std::optional<PairClass> pair_class(const ProximityComponent& x, const ProximityComponent& y,
                                    bool same_component);

bool enabled(const CollisionClasses& classes, PairClass c);

/// Whether some enabled class can involve a component of this kind.
bool involved(const CollisionClasses& classes, ComponentKind kind);

}  // namespace filosim
