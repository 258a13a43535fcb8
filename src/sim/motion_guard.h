#pragma once
// The guard against a blown-up step (docs/scene-format.md, solver.max_step_motion): after each
// step every node of every component must be finite and must have moved at most the bound.
// Cell-scale motion is slow (cores move by max_shift_per_step, 0.03 µm by default, and
// filopodia relax over tenths of a second), so a node that jumps by micrometres in one step is
// a diverging solve, not physics; the run stops there rather than writing frames of garbage.
#include <functional>
#include <string>
#include <vector>

#include "common/types.h"
#include "sim/mechanical_model.h"

namespace filosim {

class MotionGuard {
 public:
  /// The positions at the start of a step.
  void remember(const MechanicalModel& model);
  /// Throws NumericalError naming the step, the component (`name_of` its id), the node and the
  /// quantity when a node is not finite or moved farther than bound_um since remember().
  void check(const MechanicalModel& model, long step, double bound_um,
             const std::function<std::string(int)>& name_of);
  /// How far the farthest node of component `id` had moved since remember() at the last check()
  /// [µm].
  double farthest_motion_um(int id) const { return farthest_[static_cast<std::size_t>(id)]; }

 private:
  std::vector<Mat3X> start_;      // per component id: bodies, then chains
  std::vector<double> farthest_;  // per component id, at the last check()
};

}  // namespace filosim
