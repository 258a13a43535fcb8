#pragma once
// The rest geometry of a whole scene: the one entry point that `filosim validate` and runs use.
#include "geometry/cell_geometry.h"
#include "scene/scene.h"

namespace filosim {

/// Bodies and filopodia of every cell, in scene order, collision-free: each cell's body keeps
/// solver.contact_distance from the bodies and filopodia of the cells before it, and its
/// filopodia keep it from everything placed before them (own body beyond the root segment
/// included). A later cell never changes an earlier one: a conflict with an earlier cell is
/// resolved by resampling the later cell's filopodium, and where that cannot help (a body
/// placed onto an earlier cell's body or filopodium) it is an InputError naming both cells.
/// The same scene gives bit-identical geometry.
Geometry build_geometry(const Scene& scene);

}  // namespace filosim
