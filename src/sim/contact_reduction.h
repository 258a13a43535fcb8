#pragma once
// Fewer rows for a contact patch between two body surfaces.
//
// Detection reports every pair of triangles within alarm_distance (collision/contact.h). Where
// two finely meshed bodies press against each other, each triangle has a dozen partners within
// that distance, and nearly all of those rows say the same thing: W is singular on the patch,
// each row costs the response a right-hand side per body, and projected Gauss–Seidel spends its
// work shuffling impulse between equivalent rows (the Hertz test's spheres made 3000 rows at
// δ = 0.2 um). A triangle cannot pass through the other surface without passing its nearest
// triangle there first, so keeping, for every triangle on either side, its pair with the
// smallest gap keeps the patch closed with about two rows per triangle of the patch.
#include <vector>

#include "collision/contact.h"

namespace filosim {

/// Removes from `contacts` every triangle–triangle pair that is the nearest pair (smallest
/// gap_um; ties to the earlier) of neither of its two triangles. Other pairs are kept; the order
/// of those kept is unchanged. The gaps must be the rows' own (bisector_contacts.h): judged by
/// the records' closest-point gaps, which stay unsigned where a vertex has slid past an edge,
/// penetrating pairs lost to touching neighbours and the paper scenes' bodies sank up to
/// 0.15 um into each other where they pressed hardest.
void keep_nearest_triangle_pairs(std::vector<Contact>& contacts);

}  // namespace filosim
