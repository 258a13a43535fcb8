#pragma once
// solver.engine = "rigid": the Bullet rigid-body baseline of rigid/rigid_simulation.h.
#include "pipeline/internal/mechanics_engine.h"

namespace filosim::pipeline_internal {

std::unique_ptr<MechanicsEngine> make_rigid_engine(const Scene& scene, const Geometry& geometry);

}  // namespace filosim::pipeline_internal
