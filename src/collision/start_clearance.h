#pragma once
// The collision-free start against obstacles and walls (docs/scene-format.md, contact_distance):
// bodies and filopodia at rest must keep solver.contact_distance from every obstacle and wall
// whose contacts the run handles. Measured by the same detection the steps use, so a start it
// accepts is one the first step sees apart, and every obstacle kind (plane, box, sphere, mesh,
// .bullet, walls) is covered by one rule.
#include "geometry/cell_geometry.h"
#include "scene/scene.h"

namespace filosim {

/// Throws InputError naming each body or filopodium that starts closer than
/// solver.contact_distance to an obstacle or wall (both parties, the gap, what to move). Checks
/// nothing when the obstacle class or the mechanics is off (then obstacles are not simulated).
/// Throws InputError for unreadable obstacle files.
void check_obstacle_clearance(const Scene& scene, const Geometry& geometry);

}  // namespace filosim
