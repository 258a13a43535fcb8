#pragma once
// How a scene's components relax (run.json "relaxation", docs/outputs.md): per component class,
// the slowest mode's time constant and damping ratio, and whether every component's slowest
// mode is overdamped (docs/architecture.md, "Overdamped, always"). Filopodia: the mode of the
// chain clamped at its root, with the masses it is stepped with (mechanics/beam_relaxation.h);
// bodies: the mode of the free nodes with the core held (mechanics/tet_slowest_mode.h); both
// with the mass floor lowered as far as solver.min_damping_ratio and
// solver.filopodium_min_damping_ratio ask.
#include <optional>
#include <vector>

#include "mechanics/mode_damping.h"
#include "sim/mechanical_model.h"

namespace filosim {

struct ClassRelaxation {
  int components = 0;   ///< how many have a slowest mode (see the component's notes)
  int underdamped = 0;  ///< of those, how many have a damping ratio below 1
  double slowest_time_constant_s = 0.0;  ///< the largest over the class
  double smallest_damping_ratio = 0.0;   ///< the smallest over the class
};

struct Relaxation {
  ClassRelaxation bodies;
  ClassRelaxation filopodia;
  /// Per cell and per filopodium: the slowest mode (nothing if none was found) and the floor
  /// scale.
  std::vector<std::optional<ModeDamping>> body_modes, filopodium_modes;
  std::vector<double> body_floor_scales, filopodium_floor_scales;
};

/// What the components computed when they were built, at rest.
Relaxation relaxation(const MechanicalModel& model);

}  // namespace filosim
