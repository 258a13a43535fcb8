#pragma once
// The broadphase: collideTT between the trees of every pair of components whose class is on and
// whose root boxes overlap,
// collideTT of a chain's tree with itself (self pairs within one filopodium), and each plane
// against the trees; the chain filters are applied to the leaf pairs found.
#include <vector>

#include "collision/internal/proximity_component.h"

namespace filosim {

/// A primitive pair whose grown boxes overlap. a < b by component id, except that an obstacle
/// is always b; within one chain, a's segment comes first.
struct Candidate {
  int component_a = -1;
  int primitive_a = -1;
  int component_b = -1;
  int primitive_b = -1;
  PairClass pair_class = PairClass::body_body;
};

/// Every candidate, into `out` (cleared first). half_alarm_um: the growth of the leaf boxes;
/// scratch: any btDbvt, whose traversal stack is reused from call to call.
void find_candidates(ComponentList& components, const CollisionClasses& classes,
                     double half_alarm_um, btDbvt& scratch, std::vector<Candidate>& out);

}  // namespace filosim
