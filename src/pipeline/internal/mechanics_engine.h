#pragma once
// What the run reads from the mechanics, whichever engine steps it (solver.engine): the FEM
// Simulation (sim/simulation.h) or the rigid baseline (rigid/rigid_simulation.h). One small
// interface, so that every output is made by the same pipeline for both.
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "collision/contact.h"
#include "geometry/cell_geometry.h"
#include "geometry/frame.h"
#include "scene/scene.h"
#include "sim/step_record.h"

namespace filosim {
class Simulation;
}

namespace filosim::pipeline_internal {

class MechanicsEngine {
 public:
  virtual ~MechanicsEngine() = default;

  virtual const StepRecord& step() = 0;
  virtual const MechanicsTotals& totals() const = 0;
  /// The current state as output frame `index`.
  virtual Frame frame(int index) const = 0;
  /// contacts.csv rows after the last step.
  virtual std::vector<PairContacts> contact_pairs() const = 0;
  /// The contacts of the last step's detection (the contact debug files).
  virtual const std::vector<Contact>& last_contacts() const = 0;
  /// Per cell: the nodes its trajectory drives, and the von Mises stress per tetrahedron [Pa].
  virtual const std::vector<Eigen::Index>& core_nodes(int cell_index) const = 0;
  virtual VecX von_mises_stress(int cell_index) const = 0;
  /// The engine's own figures in run.json: into each `mesh` cell and filopodium entry, and
  /// sections of `run` (FEM: relaxation; rigid: rigid).
  virtual void add_report(nlohmann::json& run, nlohmann::json& mesh) const = 0;
  /// The stepper whose state a checkpoint saves (docs/outputs.md, "Checkpoints and --resume"),
  /// or null where a run cannot be resumed bit for bit: the rigid engine's Bullet world keeps
  /// solver state (contact manifolds, warm-started constraint caches) that filosim cannot
  /// save or restore.
  virtual Simulation* resumable() { return nullptr; }
};

/// The engine scene.solver.engine names.
std::unique_ptr<MechanicsEngine> make_mechanics_engine(const Scene& scene,
                                                       const Geometry& geometry);

}  // namespace filosim::pipeline_internal
