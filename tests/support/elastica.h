#pragma once
// The large-deflection elastica of a cantilever under a dead tip load: the closed-form
// reference of the beam tests (statics) and of the settling tests (where it must be reached).
#include <Eigen/Core>

namespace filosim::test {

/// Tip of the inextensible, unshearable cantilever with a dead transverse tip load,
/// α = PL²/EI, in units of L (x along the unloaded beam, y along the load).
Eigen::Vector2d elastica_tip(double alpha);

}  // namespace filosim::test
