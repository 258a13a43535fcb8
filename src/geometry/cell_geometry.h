#pragma once
// The rest geometry of one cell body, and of the whole scene.
#include <vector>

#include "common/types.h"
#include "geometry/filopodium_geometry.h"
#include "geometry/surface.h"
#include "geometry/tet_mesh.h"

namespace filosim {

/// Mesh quality figures reported in run.json ("mesh").
struct MeshQuality {
  double min_dihedral_deg = 0.0;
  double max_dihedral_deg = 0.0;
  double max_radius_edge_ratio = 0.0;  ///< circumradius / shortest edge, worst tetrahedron
};

struct CellGeometry {
  int label = 0;  ///< 1, 2, ... in scene order
  TetMesh mesh;
  Surface surface;
  Vec3 rest_centroid_um = Vec3::Zero();  ///< volume-weighted centroid at rest
  double rest_volume_um3 = 0.0;
  MeshQuality quality;
};

/// The rest geometry of a scene: cell bodies in label order, filopodia in label order
/// (docs/outputs.md: cells in file order, within a cell generated then explicit ones).
struct Geometry {
  std::vector<CellGeometry> cells;
  std::vector<FilopodiumGeometry> filopodia;
};

}  // namespace filosim
