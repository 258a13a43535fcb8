#pragma once
// What a run of the scene will cost, from its built geometry: the sizes that set the time and
// the disk space (`filosim validate` prints it, so that a scene can be sized before it runs).
#include <string>
#include <vector>

#include "geometry/cell_geometry.h"
#include "scene/scene.h"

namespace filosim {

struct RunEstimate {
  long long body_nodes = 0, body_tets = 0;
  long long filopodia = 0, filopodium_nodes = 0;
  long long unknowns = 0;  ///< 3 per body node, 6 per filopodium node (the mechanics' size)
  long long steps = 0;     ///< mechanical steps (0 with mechanics off)
  Vec3i frame_voxels = Vec3i::Zero();  ///< zero without an output grid
  double megabytes_per_frame = 0.0;    ///< images, SEG, TRA and FIL masks
  double megabytes = 0.0;              ///< over all frames
};

RunEstimate estimate_run(const Scene& scene, const Geometry& geometry);

/// The estimate as lines for a person ("bodies: 2 cells, 4,214 nodes, 20,417 tetrahedra", ...).
std::vector<std::string> describe(const RunEstimate& e);

}  // namespace filosim
