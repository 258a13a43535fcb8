#pragma once
// The stepper (paper Sect. 2.3; docs/architecture.md, data flow "mechanics"): each step
//   drivers   every core moves to its trajectory's position at the end of the step, every tip
//             force takes its schedule's value;
//   dynamics  free motion of every component alone (in parallel);
//   detection proximity on the free positions (only with effects.collisions);
//   response  root and contact rows, W = h Σ H A⁻¹ Hᵀ, projected Gauss–Seidel, correction
//             (only when there are rows).
// Non-convergence and infeasible steps are recorded (and logged, naming the cells) and the run
// goes on with the best λ found (an infeasible step's scaled down to solver.max_contact_force),
// unless solver.on_infeasible = "stop", which makes an infeasible step throw; numerical failure (a
// factorisation, NaN, a node moving farther than solver.max_step_motion in one step:
// motion_guard.h) throws.
#include <memory>
#include <vector>

#include "collision/contact.h"
#include "geometry/cell_geometry.h"
#include "geometry/frame.h"
#include "scene/scene.h"
#include "sim/relaxation.h"
#include "sim/step_record.h"

namespace filosim {

class StateReader;
class StateWriter;

class Simulation {
 public:
  Simulation(const Scene& scene, const Geometry& geometry);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advances one step and returns what it did.
  const StepRecord& step();
  const StepRecord& last_step() const;
  const MechanicsTotals& totals() const;

  /// The current state as output frame `index`.
  Frame frame(int index) const;
  /// The pairs of components in contact after the last step (contacts.csv).
  std::vector<PairContacts> contact_pairs() const;
  /// The contacts the last step's detection found (at the free positions).
  const std::vector<Contact>& last_contacts() const;

  /// Per cell: its driven core nodes, and how many nodes the mass floor raised.
  const std::vector<Eigen::Index>& core_nodes(int cell_index) const;
  int mass_floored_nodes(int cell_index) const;
  /// Per filopodium: how many of its nodes the floor raised.
  int mass_floored_nodes_of_filopodium(int filopodium_index) const;
  /// How the components relax at rest (sim/relaxation.h).
  Relaxation relaxation() const;
  /// von Mises stress per tetrahedron of a cell at the current state [Pa].
  VecX von_mises_stress(int cell_index) const;
  /// Whether any stage of the constraint layer exists (rows can occur).
  bool has_response() const;
  bool has_detection() const;

  /// The state a resumed run continues from (docs/outputs.md, "Checkpoints and --resume";
  /// common/state_archive.h): saved between steps, restored into a Simulation made from the
  /// same scene and geometry, which then steps bit for bit as the saved one would have.
  void save_run_state(StateWriter& out) const;
  void restore_run_state(StateReader& in);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace filosim
