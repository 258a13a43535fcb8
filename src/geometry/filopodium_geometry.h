#pragma once
// The rest geometry of one filopodium: a chain of beam nodes with rest frames, rooted in a
// boundary tetrahedron of its cell's body.
#include <string>
#include <vector>

#include "common/types.h"
#include "scene/scene.h"

namespace filosim {

/// A point fixed in a tetrahedron: x = Σ_i barycentric[i] · x(tets(i, tet)).
struct TetEmbedding {
  int tet = -1;
  Vec4 barycentric = Vec4::Zero();  ///< sums to 1
};

struct FilopodiumGeometry {
  int label = 0;          ///< 1…F over the scene (docs/outputs.md)
  int cell = 0;           ///< label of the owning cell
  int index_in_cell = 0;  ///< 0-based, generated first, then explicit
  std::string material;
  double radius_um = 0.0;  ///< beam and capsule radius, constant along the filopodium
  RootKind root = RootKind::clamped;
  /// 3×(k+1) beam node positions at rest [µm]; node 0 is the root, on the body surface.
  Mat3X rest_positions;
  /// One rest frame per node; its local x axis is the centreline tangent there and the frames
  /// are twist-free along the curve (parallel transport).
  std::vector<Quat> rest_rotations;
  TetEmbedding root_embedding;  ///< node 0 in the body's rest mesh; constant in time
  TipForceSpec tip_force;       ///< as specified (direction kind, period)
  double tip_force_pn = 0.0;    ///< the amplitude drawn for this filopodium (0 without)

  Eigen::Index node_count() const { return rest_positions.cols(); }
};

}  // namespace filosim
