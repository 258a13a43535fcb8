#pragma once
// Fewer rows for a contact patch between two body surfaces.
//
// Where two finely meshed bodies press on each other, each triangle has a dozen partners within
// the alarm distance, and nearly all of those rows say the same thing: W is singular on the
// patch and projected Gauss–Seidel spends its work shuffling impulse between equivalent rows. A
// triangle cannot pass through the other surface without passing its nearest triangle there
// first, so keeping, for every triangle on either side, its pair with the smallest gap keeps the
// patch closed with about two rows per triangle of the patch.
#include <vector>

#include "collision/contact.h"

namespace filosim {

/// Removes from `contacts` every pair between two surfaces that is the nearest pair (smallest
/// gap_um, which must be the rows' own gap along the bisector: contact.h; ties to the earlier)
/// of neither of its two triangles. Other contacts are kept; the order of those kept is
/// unchanged.
void keep_nearest_triangle_pairs(std::vector<Contact>& contacts);

}  // namespace filosim
