#include "sim/persisting_contacts.h"

#include <algorithm>
#include <array>

namespace filosim {
namespace {

using PairKey = std::array<int, 4>;

PairKey key_of(const Contact& c) {
  return {c.a.component, c.a.primitive, c.b.component, c.b.primitive};
}

// The side's point Σ wᵢ x(nodes[i]) at the model's current positions; an obstacle's stays.
void move_side(const MechanicalModel& model, ContactSide& side) {
  if (side.node_count == 0 || model.is_obstacle(side.component)) return;
  const bool body = side.component < model.body_count();
  const Mat3X& x = body ? model.body(side.component).positions()
                        : model.chain(side.component - model.body_count()).positions();
  Vec3 p = Vec3::Zero();
  for (int i = 0; i < side.node_count; ++i) {
    p += side.weights[i] * x.col(side.nodes[static_cast<std::size_t>(i)]);
  }
  side.point_um = p;
}

}  // namespace

void add_persisting_contacts(const std::vector<Contact>& held, const MechanicalModel& model,
                             std::vector<Contact>& contacts) {
  if (held.empty()) return;
  std::vector<PairKey> found;
  found.reserve(contacts.size());
  for (const Contact& c : contacts) found.push_back(key_of(c));
  std::sort(found.begin(), found.end());
  for (const Contact& h : held) {
    if (std::binary_search(found.begin(), found.end(), key_of(h))) continue;
    Contact c = h;
    move_side(model, c.a);
    move_side(model, c.b);
    c.gap_um = c.normal.dot(c.b.point_um - c.a.point_um) - (c.a.radius_um + c.b.radius_um);
    c.used_epa = false;
    contacts.push_back(c);
  }
}

}  // namespace filosim
