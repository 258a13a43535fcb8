#pragma once
// solver.engine = "fem": the stepper of sim/simulation.h.
#include "pipeline/internal/mechanics_engine.h"

namespace filosim::pipeline_internal {

std::unique_ptr<MechanicsEngine> make_fem_engine(const Scene& scene, const Geometry& geometry);

}  // namespace filosim::pipeline_internal
