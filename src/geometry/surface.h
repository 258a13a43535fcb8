#pragma once
// The boundary of a tetrahedral mesh: what collision detection, roots and masks work on.
#include <vector>

#include "common/types.h"

namespace filosim {

struct Surface {
  /// 3×t mesh node indices per boundary triangle, counter-clockwise seen from outside (the
  /// normal (x1 − x0) × (x2 − x0) points out of the body).
  Mat3Xi triangles;
  std::vector<int> triangle_tet;  ///< the tetrahedron each triangle is a face of
  std::vector<int> nodes;         ///< mesh nodes on the boundary, ascending
};

}  // namespace filosim
