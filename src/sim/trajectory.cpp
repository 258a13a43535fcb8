#include "sim/trajectory.h"

#include <algorithm>

namespace filosim {

Trajectory::Trajectory(const Vec3& start_um, const std::vector<Waypoint>& waypoints) {
  frames_.push_back(0.0);
  positions_.push_back(start_um);
  for (const Waypoint& w : waypoints) {
    if (w.frame == 0) continue;  // the loader guarantees it equals the start
    frames_.push_back(w.frame);
    positions_.push_back(w.position_um);
  }
}

Vec3 Trajectory::at_frame(double t) const {
  if (t <= frames_.front()) return positions_.front();
  if (t >= frames_.back()) return positions_.back();
  const auto upper = std::upper_bound(frames_.begin(), frames_.end(), t);
  const std::size_t i = static_cast<std::size_t>(upper - frames_.begin());
  const double a = (t - frames_[i - 1]) / (frames_[i] - frames_[i - 1]);
  return (1.0 - a) * positions_[i - 1] + a * positions_[i];
}

}  // namespace filosim
