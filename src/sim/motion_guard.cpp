#include "sim/motion_guard.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "common/error.h"

namespace filosim {

void MotionGuard::remember(const MechanicalModel& model) {
  const int n = model.body_count() + model.chain_count();
  start_.resize(static_cast<std::size_t>(n));
  for (int id = 0; id < n; ++id) start_[static_cast<std::size_t>(id)] = model.positions(id);
}

void MotionGuard::check(const MechanicalModel& model, long step, double bound_um,
                        const std::function<std::string(int)>& name_of) {
  // The node that moved farthest is named: a diverging filopodium drags its body along, and
  // the one to blame is the one that moved most.
  double farthest = 0.0;
  int farthest_id = -1;
  Eigen::Index farthest_node = -1;
  farthest_.assign(start_.size(), 0.0);
  for (int id = 0; id < static_cast<int>(start_.size()); ++id) {
    const Mat3X& now = model.positions(id);
    const Mat3X& before = start_[static_cast<std::size_t>(id)];
    for (Eigen::Index i = 0; i < now.cols(); ++i) {
      if (!now.col(i).allFinite()) {
        throw NumericalError("step " + std::to_string(step) + ": node " + std::to_string(i) +
                             " of " + name_of(id) + " has a position that is not finite");
      }
      const double moved = (now.col(i) - before.col(i)).norm();
      double& own = farthest_[static_cast<std::size_t>(id)];
      own = std::max(own, moved);
      if (moved > farthest) {
        farthest = moved;
        farthest_id = id;
        farthest_node = i;
      }
    }
  }
  if (farthest <= bound_um) return;
  std::ostringstream msg;
  msg << std::setprecision(3) << "step " << step << ": node " << farthest_node << " of "
      << name_of(farthest_id) << " moved " << farthest
      << " um in one step, more than solver.max_step_motion = " << bound_um
      << " um: the mechanics diverged (forces out of bounds, or constraints that cannot all be "
         "met)";
  throw NumericalError(msg.str());
}

}  // namespace filosim
