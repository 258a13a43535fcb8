// The FEM engine (sim/simulation.h) behind the run's MechanicsEngine interface.
#include "pipeline/internal/fem_engine.h"

#include "pipeline/internal/forwarding_engine.h"
#include "pipeline/internal/run_report.h"
#include "sim/simulation.h"

namespace filosim::pipeline_internal {
namespace {

class FemEngine final : public ForwardingEngine<Simulation> {
 public:
  using ForwardingEngine::ForwardingEngine;

  VecX von_mises_stress(int c) const override { return sim_.von_mises_stress(c); }
  Simulation* resumable() override { return &sim_; }

  void add_report(nlohmann::json& run, nlohmann::json& mesh) const override {
    const Relaxation relaxation = sim_.relaxation();
    for (std::size_t c = 0; c < geometry_.cells.size(); ++c) {
      mesh["cells"][c]["core_nodes"] = sim_.core_nodes(static_cast<int>(c)).size();
      mesh["cells"][c]["mass_floored_nodes"] = sim_.mass_floored_nodes(static_cast<int>(c));
      add_mode_report(mesh["cells"][c], relaxation.body_floor_scales[c], relaxation.body_modes[c]);
    }
    for (std::size_t f = 0; f < geometry_.filopodia.size(); ++f) {
      mesh["filopodia"][f]["mass_floored_nodes"] =
          sim_.mass_floored_nodes_of_filopodium(static_cast<int>(f));
      add_mode_report(mesh["filopodia"][f], relaxation.filopodium_floor_scales[f],
                      relaxation.filopodium_modes[f]);
    }
    run["relaxation"] = relaxation_report(relaxation);
  }
};

}  // namespace

std::unique_ptr<MechanicsEngine> make_fem_engine(const Scene& scene, const Geometry& geometry) {
  return std::make_unique<FemEngine>(scene, geometry);
}

}  // namespace filosim::pipeline_internal
