#include "collision/internal/proximity_component.h"

#include <vector>

namespace filosim {

btDbvtVolume ProximityComponent::volume(int i, double half_alarm_um) const {
  switch (kind) {
    case ComponentKind::body: return body->volume(i, half_alarm_um);
    case ComponentKind::chain: return chain->volume(i, half_alarm_um);
    case ComponentKind::obstacle: break;
  }
  return obstacle->volume(i, half_alarm_um);
}

int ProximityComponent::tree_primitive_count() const {
  if (!active) return 0;
  switch (kind) {
    case ComponentKind::body: return body->primitive_count();
    case ComponentKind::chain: return chain->primitive_count();
    case ComponentKind::obstacle: break;
  }
  return static_cast<int>(obstacle->pieces().size());
}

int ProximityComponent::primitive_count() const {
  const int planes = active && obstacle ? static_cast<int>(obstacle->planes().size()) : 0;
  return tree_primitive_count() + planes;
}

void ProximityComponent::rebuild_tree(double half_alarm_um) {
  std::vector<btDbvtVolume> volumes(static_cast<std::size_t>(tree_primitive_count()));
  for (std::size_t i = 0; i < volumes.size(); ++i) {
    volumes[i] = volume(static_cast<int>(i), half_alarm_um);
  }
  tree.build(volumes);
  dirty = false;
}

void ProximityComponent::refit(double half_alarm_um) {
  // One loop per kind, so that each leaf's box is computed inline: through volume(), a call into
  // another file and a switch per leaf, the refit was the profile's largest detection item.
  switch (kind) {
    case ComponentKind::body:
      tree.refit([&](int i) { return body->volume(i, half_alarm_um); });
      break;
    case ComponentKind::chain:
      tree.refit([&](int i) { return chain->volume(i, half_alarm_um); });
      break;
    case ComponentKind::obstacle:
      tree.refit([&](int i) { return obstacle->volume(i, half_alarm_um); });
      break;
  }
  dirty = false;
}

std::optional<PairClass> pair_class(const ProximityComponent& x, const ProximityComponent& y,
                                    bool same_component) {
  using K = ComponentKind;
  if (x.kind == K::obstacle && y.kind == K::obstacle) return std::nullopt;
  if (x.kind == K::obstacle || y.kind == K::obstacle) return PairClass::obstacle;
  if (same_component) {
    if (x.kind == K::chain) return PairClass::self;  // non-neighbouring segments
    return std::nullopt;                             // bodies do not collide with themselves
  }
  if (x.cell == y.cell) {
    if (x.kind == K::body && y.kind == K::body) return std::nullopt;
    return PairClass::self;
  }
  if (x.kind == K::body && y.kind == K::body) return PairClass::body_body;
  if (x.kind == K::chain && y.kind == K::chain) return PairClass::filopodium_filopodium;
  return PairClass::body_filopodium;
}

bool enabled(const CollisionClasses& classes, PairClass c) {
  switch (c) {
    case PairClass::body_body: return classes.body_body;
    case PairClass::body_filopodium: return classes.body_filopodium;
    case PairClass::filopodium_filopodium: return classes.filopodium_filopodium;
    case PairClass::self: return classes.self;
    case PairClass::obstacle: return classes.obstacle;
  }
  return false;
}

bool involved(const CollisionClasses& c, ComponentKind kind) {
  switch (kind) {
    case ComponentKind::body: return c.body_body || c.body_filopodium || c.self || c.obstacle;
    case ComponentKind::chain:
      return c.body_filopodium || c.filopodium_filopodium || c.self || c.obstacle;
    case ComponentKind::obstacle: return c.obstacle;
  }
  return false;
}

}  // namespace filosim
