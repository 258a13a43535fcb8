#pragma once
// The broadphase: collideTT between the trees of every pair of components whose class is on and
// whose root boxes overlap,
// collideTT of a chain's tree with itself (self pairs within one filopodium), and each plane
// against the trees; the chain filters are applied to the leaf pairs found.
#include <span>
#include <vector>

#include "collision/internal/proximity_component.h"

namespace filosim {

/// Every primitive pair whose grown boxes overlap (the candidates), into `out` (cleared first),
/// none with a component left out by `without` (left_out()): the others in the same order as
/// with none left out. half_alarm_um: the growth of the leaf boxes; scratch: any btDbvt, whose
/// traversal stack is reused from call to call. The trees of left-out components are not read.
void find_candidates(ComponentList& components, const CollisionClasses& classes,
                     double half_alarm_um, std::span<const char> without, btDbvt& scratch,
                     std::vector<PrimitivePair>& out);

}  // namespace filosim
