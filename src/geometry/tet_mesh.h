#pragma once
// A tetrahedral mesh at rest: the shape of one cell body.
#include "common/types.h"

namespace filosim {

struct TetMesh {
  Mat3X rest_positions;  ///< 3×n node positions at rest [µm]
  /// 4×m node indices per tetrahedron, positively oriented:
  /// det[x1 − x0, x2 − x0, x3 − x0] > 0 at rest.
  Mat4Xi tets;

  Eigen::Index node_count() const { return rest_positions.cols(); }
  Eigen::Index tet_count() const { return tets.cols(); }
};

}  // namespace filosim
