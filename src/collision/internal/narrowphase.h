#pragma once
// The narrowphase of one candidate: the pair kind picks the routine (exact closed forms for
// triangle–triangle and capsule–capsule, GJK for capsule–triangle and convex obstacles,
// analytic planes), and the result becomes a Contact of the two components.
#include <optional>
#include <vector>

#include "collision/internal/broadphase.h"
#include "collision/internal/gjk_query.h"

namespace filosim {

/// The contact of a primitive pair if its surfaces are closer than alarm_um (contact.h's
/// rules), which must be finite.
std::optional<Contact> narrowphase(const ComponentList& components, const PrimitivePair& candidate,
                                   GjkQuery& gjk, double alarm_um);

}  // namespace filosim
