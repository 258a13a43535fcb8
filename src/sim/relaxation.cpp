#include "sim/relaxation.h"

#include <algorithm>

namespace filosim {
namespace {

void add(ClassRelaxation& c, const ModeDamping& mode) {
  const double ratio = mode.damping_ratio(), tau = mode.time_constant_s();
  c.slowest_time_constant_s = c.components == 0 ? tau : std::max(c.slowest_time_constant_s, tau);
  c.smallest_damping_ratio = c.components == 0 ? ratio : std::min(c.smallest_damping_ratio, ratio);
  ++c.components;
  c.underdamped += !mode.overdamped();
}

}  // namespace

Relaxation relaxation(const MechanicalModel& model) {
  Relaxation r;
  for (int c = 0; c < model.body_count(); ++c) {
    const TetBody& body = model.body(c);
    r.body_modes.push_back(body.slowest_mode());
    r.body_floor_scales.push_back(body.mass_floor_scale());
    if (body.slowest_mode()) add(r.bodies, *body.slowest_mode());
  }
  for (int f = 0; f < model.chain_count(); ++f) {
    const BeamChain& chain = model.chain(f);
    r.filopodium_modes.push_back(chain.slowest_mode());
    r.filopodium_floor_scales.push_back(chain.floor_scale());
    if (chain.slowest_mode()) add(r.filopodia, *chain.slowest_mode());
  }
  return r;
}

}  // namespace filosim
