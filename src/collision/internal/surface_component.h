#pragma once
// A cell body as the proximity layer sees it: its boundary triangles over its node positions.
#include <vector>

#include "collision/internal/pair_geometry.h"
#include "collision/internal/primitive_tree.h"
#include "geometry/surface.h"

namespace filosim {

struct SurfaceComponent {
  Mat3Xi triangles;               ///< 3×t mesh node indices, outward CCW (Surface::triangles)
  std::vector<int> triangle_tet;  ///< the tetrahedron of each triangle (may be empty)
  Mat3X positions;                ///< 3×n node positions [µm], the whole mesh

  int primitive_count() const { return static_cast<int>(triangles.cols()); }
  TriangleVertices triangle(int t) const {
    return {positions.col(triangles(0, t)), positions.col(triangles(1, t)),
            positions.col(triangles(2, t))};
  }
  /// The triangle's box grown by `expand` [µm].
  btDbvtVolume volume(int t, double expand) const { return expanded_box(triangle(t), expand); }
};

}  // namespace filosim
