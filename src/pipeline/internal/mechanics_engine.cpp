#include "pipeline/internal/mechanics_engine.h"

#include "pipeline/internal/fem_engine.h"
#include "pipeline/internal/rigid_engine.h"

namespace filosim::pipeline_internal {

std::unique_ptr<MechanicsEngine> make_mechanics_engine(const Scene& scene,
                                                       const Geometry& geometry) {
  return scene.solver.engine == Engine::rigid ? make_rigid_engine(scene, geometry)
                                              : make_fem_engine(scene, geometry);
}

}  // namespace filosim::pipeline_internal
