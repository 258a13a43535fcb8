#pragma once
// The state snapshot every stage after the mechanics reads (docs/architecture.md, data flow).
#include <vector>

#include "common/types.h"
#include "geometry/cell_geometry.h"

namespace filosim {

struct Frame {
  int index = 0;                      ///< output frame number, 0 = initial state
  double time_s = 0.0;                ///< mechanical time: index × steps_per_frame × time_step
  std::vector<Mat3X> body_positions;  ///< per cell: 3×n current node positions [µm]
  std::vector<Mat3X> filopodium_positions;              ///< per filopodium: 3×(k+1) [µm]
  std::vector<std::vector<Quat>> filopodium_rotations;  ///< per filopodium: node frames
  std::vector<Vec3> core_centers_um;                    ///< per cell: the driven core's centre
  std::vector<Vec3> tip_forces_pn;  ///< per filopodium: the tip force applied [pN]
};

/// The frame of the rest geometry (frame 0 of a run without mechanics).
inline Frame rest_frame(const Geometry& g) {
  Frame f;
  for (const auto& c : g.cells) {
    f.body_positions.push_back(c.mesh.rest_positions);
    f.core_centers_um.push_back(c.rest_centroid_um);
  }
  for (const auto& fil : g.filopodia) {
    f.filopodium_positions.push_back(fil.rest_positions);
    f.filopodium_rotations.push_back(fil.rest_rotations);
    f.tip_forces_pn.push_back(Vec3::Zero());
  }
  return f;
}

}  // namespace filosim
