#pragma once
// The force on a filopodium's tip over a run (docs/scene-format.md, tip_force): a world-fixed
// vector of the drawn amplitude whose direction is "lateral" (perpendicular to the rest tip
// tangent, random azimuth), "tangent" (the rest tip tangent, pointing out of the filopodium),
// "random" or a given vector. With a period, a new direction is drawn after that many frames (the
// period itself drawn from its range each time) and applies from the first step after that
// frame.
#include <algorithm>
#include <vector>

#include "common/random.h"
#include "common/types.h"
#include "geometry/cell_geometry.h"
#include "geometry/filopodium_geometry.h"
#include "scene/scene.h"

namespace filosim {

class TipForceSchedule {
 public:
  /// `frames`: frames of the run. Directions come from `stream` (one per filopodium).
  TipForceSchedule(const FilopodiumGeometry& filopodium, int frames, RandomStream stream);

  /// No force in any frame.
  static TipForceSchedule none();

  /// The force during a step that starts at output frame `frame` (0-based) [pN].
  Vec3 force_during_frame(int frame) const;
  /// The force output frame `frame` reports: that of the steps which led to it (frame 0: that
  /// of the first steps) [pN].
  Vec3 force_reported_at(int frame) const { return force_during_frame(std::max(0, frame - 1)); }

 private:
  TipForceSchedule() = default;

  std::vector<int> change_frames_;  ///< ascending, first 0
  std::vector<Vec3> forces_;
};

/// One schedule per filopodium of `geometry`, in order: drawn from the scene's "tip_force"
/// stream (per cell and filopodium) where effects.tip_forces is on and the filopodium has a tip
/// force, none() elsewhere. Both engines call it, so they push with the same forces.
std::vector<TipForceSchedule> tip_force_schedules(const Scene& scene, const Geometry& geometry);

}  // namespace filosim
