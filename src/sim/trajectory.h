#pragma once
// The driven core's path (docs/scene-format.md, [cell.trajectory]): piecewise linear in time
// through (frame 0, body.center) and the waypoints; after the last waypoint the core stays.
#include <vector>

#include "common/types.h"
#include "scene/scene.h"

namespace filosim {

class Trajectory {
 public:
  /// `start_um`: the core's position at frame 0 (its rest centroid).
  Trajectory(const Vec3& start_um, const std::vector<Waypoint>& waypoints);

  /// Position at a (fractional) frame time: step s of a run ends at frame time
  /// s / steps_per_frame.
  Vec3 at_frame(double frame_time) const;

 private:
  std::vector<double> frames_;
  std::vector<Vec3> positions_;
};

}  // namespace filosim
