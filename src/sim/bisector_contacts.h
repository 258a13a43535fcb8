#pragma once
// Contacts between two body surfaces, triangle against triangle, as their rows see them.
//
// The closest-point direction of such a contact record is unreliable: when a vertex slides past
// an edge of the other surface the two triangles cross without either closest point lying
// directly behind the other face, so the direction flips while the gap stays positive
// (collision/contact.h keeps the unsigned distance there). Such a row contradicts its
// neighbours; PGS answered it with cancelling impulses of 10⁵–10⁸ pN and lost the contact. Rows
// therefore push along the bisector of the two outward normals, n = normalize(n_a − n_b), along
// which every row of a contact patch pushes the same way.
//
// The gap must then be measured along n too, between the points of the two triangles that face
// each other along it (collision/directional_depth.h): the first to meet when b moves along
// −n, a crossing reading as negative. The projection n·(p_b − p_a) of the closest points is not
// a distance for triangles offset sideways: it made rows of pairs that were far apart read as
// touching, flagged steps infeasible with the kinematic surfaces 0.019 um apart, and, used to
// pick each triangle's nearest pair (contact_reduction.h), preferred such pairs to the ones
// that mattered. Triangles that do not face each other along n at all cannot meet by moving
// along it; their pair is no row (the neighbouring pairs that face carry the contact there).
#include <vector>

#include "collision/contact.h"
#include "sim/mechanical_model.h"

namespace filosim {

/// Rewrites every triangle–triangle contact of `contacts` at the model's current positions:
/// normal along the bisector of the outward normals, points, weights and gap of the triangles'
/// nearest approach along it; removes those whose triangles do not face each other along it.
/// Faces parallel and alike (no bisector) and all other contacts are left as they are.
void put_body_pairs_along_bisector(std::vector<Contact>& contacts, const MechanicalModel& model);

}  // namespace filosim
