#pragma once
// One row per plane for a primitive against an obstacle.
//
// A mesh obstacle's flat side is usually many coplanar faces (a box side split into two
// triangles, or into hundreds for a finer mesh), and a primitive lying over several of them
// gets a row from each (contact.h, "Mesh obstacles"): all along the same normal, against the
// same plane, each at the primitive's lowest point over its own face. They are one constraint,
// and the copies make W singular on the patch and multiply the projected Gauss–Seidel sweeps.
// The binding copy is the one with the smallest gap (the primitive's lowest point over all of
// those faces), so that one is kept.
#include <vector>

#include "collision/contact.h"

namespace filosim {

/// Removes from `contacts` every contact against an obstacle that has, for the same primitive
/// and obstacle, a partner with the same normal and the same plane (n · point on the obstacle)
/// and a smaller gap (ties to the earlier). Other contacts and the order of those kept are
/// unchanged.
void keep_one_row_per_plane(std::vector<Contact>& contacts);

}  // namespace filosim
