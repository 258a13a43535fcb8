#pragma once
// Brute-force gaps of a built geometry (every primitive pair, no bounding volumes), the oracle
// for the collision-free start.
#include <limits>

#include "geometry/cell_geometry.h"

namespace filosim::test {

struct SceneGaps {
  double body_body = std::numeric_limits<double>::infinity();  ///< different cells
  double filopodium_other_body = std::numeric_limits<double>::infinity();
  double filopodium_own_body = std::numeric_limits<double>::infinity();  ///< from segment 1 on
  double filopodium_filopodium = std::numeric_limits<double>::infinity();
};

SceneGaps brute_force_gaps(const Geometry& g);

}  // namespace filosim::test
