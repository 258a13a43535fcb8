#pragma once
// The force on a filopodium's tip over a run (docs/scene-format.md, tip_force): a world-fixed
// vector of the drawn amplitude whose direction is "lateral" (perpendicular to the rest tip
// tangent, random azimuth), "tangent" (the rest tip tangent, pointing out of the filopodium),
// "random" or a given vector. With a period, a new direction is drawn after that many frames (the
// period itself drawn from its range each time) and applies from the first step after that
// frame.
#include <vector>

#include "common/random.h"
#include "common/types.h"
#include "geometry/filopodium_geometry.h"

namespace filosim {

class TipForceSchedule {
 public:
  /// `frames`: frames of the run. Directions come from `stream` (one per filopodium).
  TipForceSchedule(const FilopodiumGeometry& filopodium, int frames, RandomStream stream);

  /// The force during a step that starts at output frame `frame` (0-based) [pN].
  Vec3 force_during_frame(int frame) const;

 private:
  std::vector<int> change_frames_;  ///< ascending, first 0
  std::vector<Vec3> forces_;
};

}  // namespace filosim
