#pragma once
// The calls both engines answer alike, forwarded to the engine's stepper (sim::Simulation or
// rigid::RigidSimulation, which share these member functions); an engine adds only its stress
// and its run.json figures.
#include "pipeline/internal/mechanics_engine.h"

namespace filosim::pipeline_internal {

template <class Stepper>
class ForwardingEngine : public MechanicsEngine {
 public:
  ForwardingEngine(const Scene& scene, const Geometry& geometry)
      : geometry_(geometry), sim_(scene, geometry) {}

  const StepRecord& step() override { return sim_.step(); }
  const MechanicsTotals& totals() const override { return sim_.totals(); }
  Frame frame(int index) const override { return sim_.frame(index); }
  std::vector<PairContacts> contact_pairs() const override { return sim_.contact_pairs(); }
  const std::vector<Contact>& last_contacts() const override { return sim_.last_contacts(); }
  const std::vector<Eigen::Index>& core_nodes(int c) const override { return sim_.core_nodes(c); }

 protected:
  const Geometry& geometry_;
  Stepper sim_;
};

}  // namespace filosim::pipeline_internal
