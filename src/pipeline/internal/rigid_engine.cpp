// The rigid baseline (rigid/rigid_simulation.h) behind the run's MechanicsEngine interface.
#include "pipeline/internal/rigid_engine.h"

#include "pipeline/internal/forwarding_engine.h"
#include "rigid/rigid_simulation.h"

namespace filosim::pipeline_internal {
namespace {

class RigidEngine final : public ForwardingEngine<rigid::RigidSimulation> {
 public:
  using ForwardingEngine::ForwardingEngine;

  // A rigid body carries no strain.
  VecX von_mises_stress(int c) const override {
    return VecX::Zero(geometry_.cells[static_cast<std::size_t>(c)].mesh.tet_count());
  }

  void add_report(nlohmann::json& run, nlohmann::json& mesh) const override {
    const rigid::RigidReport& r = sim_.report();
    for (std::size_t c = 0; c < geometry_.cells.size(); ++c) {
      mesh["cells"][c]["core_nodes"] = sim_.core_nodes(static_cast<int>(c)).size();
      mesh["cells"][c]["rigid_shape"] = r.bodies[c].shape;
      mesh["cells"][c]["shape_pieces"] = r.bodies[c].pieces;
      mesh["cells"][c]["hull_vertices"] = r.bodies[c].hull_vertices;
      mesh["cells"][c]["hull_concavity_um"] = r.bodies[c].hull_concavity_um;
      mesh["cells"][c]["shape_concavity_um"] = r.bodies[c].concavity_um;
    }
    for (std::size_t f = 0; f < geometry_.filopodia.size(); ++f) {
      mesh["filopodia"][f]["chain_time_constant_s"] = r.chain_time_constants_s[f];
    }
    run["rigid"] = {{"substeps", r.scaling.substeps},
                    {"substep_s", r.scaling.substep_s},
                    {"mass_scale", r.scaling.mass_scale},
                    {"joint_sampling", r.scaling.joint_sampling},
                    {"solver_iterations", r.scaling.solver_iterations},
                    {"excluded_rest_pairs", r.excluded_pairs}};
  }
};

}  // namespace

std::unique_ptr<MechanicsEngine> make_rigid_engine(const Scene& scene, const Geometry& geometry) {
  return std::make_unique<RigidEngine>(scene, geometry);
}

}  // namespace filosim::pipeline_internal
