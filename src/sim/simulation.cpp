#include "sim/simulation.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>

#include "collision/contact_set.h"
#include "collision/scene_proximity.h"
#include "common/error.h"
#include "common/log.h"
#include "common/random.h"
#include "common/state_archive.h"
#include "common/stopwatch.h"
#include "common/units.h"
#include "mechanics/constraint_warm_start.h"
#include "mechanics/pgs.h"
#include "sim/contact_rows.h"
#include "sim/deferred_rows.h"
#include "sim/mechanical_model.h"
#include "sim/motion_guard.h"
#include "sim/root_attachment.h"
#include "sim/tip_force_schedule.h"
#include "sim/trajectory.h"

namespace filosim {

struct Simulation::Impl {
  Impl(const Scene& s, const Geometry& g);

  StepTime time() const;  // of the step last taken (or being taken)
  void drive();
  void hand_positions_to_detection();
  void free_motions_and_hold();
  void measure_contacts();
  void make_rows();
  PgsResult solve_rows();
  void record_response(const PgsResult& result);
  void finish_record();
  std::string cells_of(const std::vector<int>& components) const;
  // What carries over from one step to the next: the step count and totals, the warm start,
  // the one-time warnings and every component's state. The contact set, the motion guard and
  // the drivers are taken afresh at every step's start; the step's rows and contacts are
  // only read before the next step.
  template <class Archive>
  void persist_run_state(Archive& archive) {
    archive(step)(totals)(memory)(warned_infeasible)(warned_unconverged)(warned_fast);
    for (int c = 0; c < model.body_count(); ++c) archive(model.body(c));
    for (int f = 0; f < model.chain_count(); ++f) archive(model.chain(f));
  }

  const Scene& scene;
  const Geometry& geometry;
  ComponentIndex index;
  MechanicalModel model;
  std::vector<Trajectory> trajectories;
  std::vector<TipForceSchedule> tip_forces;  // one per filopodium (tip_force_schedules)
  std::unique_ptr<ContactSet> contact_set;   // null without effects.collisions
  std::vector<RootAttachment> roots;
  ImpulseMemory memory;
  MotionGuard guard;
  PgsSettings pgs;
  long step = 0;
  StepRecord record;
  MechanicsTotals totals;
  // The step's, at the free positions: the contact set's own list (collision/contact_set.h),
  // valid until its next measure(); none without collisions.
  const std::vector<Contact>* contacts = &no_contacts;
  static inline const std::vector<Contact> no_contacts;
  std::vector<ConstraintRow> rows;
  VecX impulse, violation_after;
  bool warned_infeasible = false, warned_unconverged = false, warned_fast = false;

  void count_fast_filopodia();
};

Simulation::Impl::Impl(const Scene& s, const Geometry& g)
    : scene(s), geometry(g), index(s, g), model(s, g) {
  if (auto layer = make_scene_proximity(s, g)) {
    contact_set = std::make_unique<ContactSet>(std::move(layer));
    // A lightened filopodium moves too far in its free motion for its pairs to be measured
    // again there (collision/contact_set.h).
    for (int f = 0; f < model.chain_count(); ++f) {
      if (model.chain(f).floor_scale() < 1.0) contact_set->carry_all_pairs_of(index.filopodium(f));
    }
  }
  for (std::size_t c = 0; c < g.cells.size(); ++c) {
    trajectories.emplace_back(g.cells[c].rest_centroid_um, s.cells[c].trajectory.waypoints);
  }
  for (std::size_t f = 0; f < g.filopodia.size(); ++f) {
    const FilopodiumGeometry& fil = g.filopodia[f];
    const int id = index.filopodium(static_cast<int>(f));
    roots.emplace_back(g.cells[static_cast<std::size_t>(index.cell_of(id))], fil,
                       index.body(index.cell_of(id)), id);
  }
  tip_forces = tip_force_schedules(s, g);
  pgs.tolerance = s.solver.tolerance;
  pgs.contact_distance_um = s.solver.contact_distance_um;
  pgs.max_iterations = s.solver.max_iterations;
  pgs.impulse_limit = s.solver.max_contact_force_pn * s.info.time_step_s;
}

StepTime Simulation::Impl::time() const {
  return {step, scene.info.steps_per_frame, scene.info.time_step_s};
}

void Simulation::Impl::drive() {
  const StepTime t = time();
  for (int c = 0; c < model.body_count(); ++c) {
    model.body(c).set_core_target(
        trajectories[static_cast<std::size_t>(c)].at_frame(t.frame_time()));
  }
  for (int f = 0; f < model.chain_count(); ++f) {
    model.chain(f).set_tip_force(
        tip_forces[static_cast<std::size_t>(f)].force_during_frame(t.frame_started_in()));
  }
}

// The proximity layer keeps its own copy of the positions.
void Simulation::Impl::hand_positions_to_detection() {
  for (int id = 0; id < index.movable(); ++id) {
    contact_set->layer().set_positions(id, model.positions(id));
  }
}

// Root rows, then one contact row per contact record (sim/contact_rows.h).
void Simulation::Impl::make_rows() {
  rows.clear();
  for (std::size_t f = 0; f < roots.size(); ++f) {
    const int cell = geometry.filopodia[f].cell - 1;
    roots[f].append_rows(model.body(cell), model.chain(static_cast<int>(f)), static_cast<int>(f),
                         rows);
  }
  record.equality_rows = static_cast<int>(rows.size());
  append_contact_rows(*contacts, model, scene.solver.contact_distance_um, rows);
  record.contact_rows = static_cast<int>(rows.size()) - record.equality_rows;
  record.epa_contacts = static_cast<int>(std::count_if(
      contacts->begin(), contacts->end(), [](const Contact& c) { return c.used_epa; }));
  impulse.resize(0);  // the last step's λ and δ belong to its rows
  violation_after.resize(0);
}

// W = h Σ H A⁻¹ Hᵀ, projected Gauss–Seidel for λ, the correction A⁻¹ Hᵀ λ of every component,
// with the contact rows far from touching checked at the correction rather than solved
// (sim/deferred_rows.h). The rows are reordered: those of the final problem first.
PgsResult Simulation::Impl::solve_rows() {
  VecX start = scene.solver.warm_start ? memory.starting_impulse(rows)
                                       : VecX::Zero(static_cast<Eigen::Index>(rows.size()));
  DeferredSolution solved =
      solve_deferring_far_rows(rows, record.equality_rows, std::move(start), model.components(),
                               scene.info.time_step_s, pgs, scene.solver.defer_margin_um);
  if (solved.result.outcome == PgsOutcome::not_finite) {
    throw NumericalError("step " + std::to_string(step) +
                         ": NaN or Inf in the constraint problem of " +
                         cells_of(components_of(rows, solved.result.involved_rows)));
  }
  impulse = std::move(solved.impulse);
  violation_after = std::move(solved.violation);
  memory.remember(rows, impulse);
  record.deferred_rows = static_cast<int>(solved.deferred);
  record.response_rounds = solved.rounds;
  return solved.result;
}

// The response's figures, and what an infeasible or unconverged step does (simulation.h).
void Simulation::Impl::record_response(const PgsResult& result) {
  // Sweeps and subspace CG iterations alike, of all its solves: the work that
  // solver.max_iterations bounds (for each solve).
  record.pgs_iterations = result.iterations + result.subspace_iterations;
  record.pgs_residual_um = result.residual_um;
  record.pgs_converged = result.converged();
  if (result.outcome == PgsOutcome::infeasible) {
    record.infeasible = true;
    // A contact row on driven core nodes only has no entries, so its components come from
    // its contact record: a body driven into a wall is named, not just "static obstacles".
    std::vector<int> involved = components_of(rows, result.involved_rows);
    for (Eigen::Index r : result.involved_rows) {
      const int source = rows[static_cast<std::size_t>(r)].source;
      if (source < 0) continue;
      const Contact& c = (*contacts)[static_cast<std::size_t>(source)];
      involved.push_back(c.a.component);
      involved.push_back(c.b.component);
    }
    record.infeasible_cells = cells_of(involved);
    const std::string why =
        result.beyond_impulse_limit
            ? "no forces within solver.max_contact_force = " +
                  format_quantity(scene.solver.max_contact_force_pn, Dimension::force) +
                  " per row meet them: a filopodium trapped, or squeezed between surfaces that "
                  "barely give"
            : "cores driven into each other or a filopodium trapped";
    if (scene.solver.on_infeasible == InfeasiblePolicy::stop) {
      throw NumericalError("step " + std::to_string(step) +
                           ": the constraints cannot all be met (" + record.infeasible_cells +
                           "): " + why + ", and solver.on_infeasible = \"stop\"");
    }
    if (!warned_infeasible) {
      log_warning("step " + std::to_string(step) + ": the constraints cannot all be met (" +
                  record.infeasible_cells + "): " + why +
                  "; the run goes on with the best forces found, capped at "
                  "solver.max_contact_force, and steps.csv counts such steps");
      warned_infeasible = true;
    }
  } else if (!result.converged() && !warned_unconverged) {
    log_warning("step " + std::to_string(step) + ": projected Gauss-Seidel reached " +
                "solver.max_iterations (" + std::to_string(result.iterations) + " sweeps + " +
                std::to_string(result.subspace_iterations) +
                " subspace iterations) with residual " + std::to_string(result.residual_um) +
                " um; later such steps are only counted " + "(run.json, steps.csv)");
    warned_unconverged = true;
  }
  const double h = scene.info.time_step_s;
  for (std::size_t i = static_cast<std::size_t>(record.equality_rows); i < rows.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    const double gap = violation_after[r] + scene.solver.contact_distance_um;
    record.max_penetration_um = std::max(record.max_penetration_um, -gap);
    record.total_normal_force_pn += impulse[r] / h;
  }
}

void Simulation::Impl::finish_record() {
  for (std::size_t f = 0; f < roots.size(); ++f) {
    const int cell = geometry.filopodia[f].cell - 1;
    record.max_attachment_error_um =
        std::max(record.max_attachment_error_um,
                 roots[f].position_error_um(model.body(cell), model.chain(static_cast<int>(f))));
  }
  for (int c = 0; c < model.body_count(); ++c) {
    record.body_cg_iterations += model.body(c).last_free_motion_iterations();
    record.body_factorizations += model.body(c).last_free_motion_factorized();
  }
  // Each component alone, in parallel (a body's energy evaluates its element state, which the
  // next free motion reuses), summed in component order.
  const auto components = model.components();
  std::vector<double> kinetic(components.size()), elastic(components.size());
  for_each_component(components.size(), [&](std::size_t i) {
    kinetic[i] = components[i]->kinetic_energy();
    elastic[i] = components[i]->elastic_energy();
  });
  for (std::size_t i = 0; i < components.size(); ++i) {
    record.kinetic_energy += kinetic[i];
    record.elastic_energy += elastic[i];
  }
}

std::string Simulation::Impl::cells_of(const std::vector<int>& components) const {
  std::vector<int> cells;
  for (int id : components) {
    const int cell = index.cell_of(id);
    if (cell >= 0 && std::find(cells.begin(), cells.end(), cell) == cells.end())
      cells.push_back(cell);
  }
  std::sort(cells.begin(), cells.end());
  std::string out;
  for (int c : cells) {
    if (!out.empty()) out += ", ";
    out += "cell " + std::to_string(c + 1) + " (\"" +
           scene.cells[static_cast<std::size_t>(c)].name + "\")";
  }
  return out.empty() ? "static obstacles" : out;
}

// The pairs at the step's start are found alongside the free motions: the proximity layer works on
// its own copy of the start positions, so the two share no state. It is one more task among
// the components', after the bodies (the longest) and before the chains, so that the thread
// that finishes its body first takes it. Its time is its own (detection); the dynamics' is the
// wall time of all of them.
void Simulation::Impl::free_motions_and_hold() {
  const auto components = model.components();
  const std::size_t bodies = static_cast<std::size_t>(model.body_count());
  const std::size_t hold = contact_set ? 1 : 0;
  if (contact_set) hand_positions_to_detection();
  std::vector<StepStatus> status(components.size(), StepStatus::ok);
  double hold_ms = 0.0;
  Stopwatch clock;
  for_each_component(components.size() + hold, [&](std::size_t task) {
    if (hold == 1 && task == bodies) {
      Stopwatch own;
      contact_set->hold();
      hold_ms = 1e3 * own.seconds();
      return;
    }
    const std::size_t i = task < bodies || hold == 0 ? task : task - 1;
    status[i] = components[i]->free_motion();
  });
  record.ms_dynamics = 1e3 * clock.seconds();
  record.ms_detection = hold_ms;
  for (std::size_t i = 0; i < status.size(); ++i) {
    if (status[i] != StepStatus::ok) {
      throw NumericalError("step " + std::to_string(step) + ", free motion of " +
                           index.name(static_cast<int>(i)) + ": " + to_string(status[i]));
    }
  }
}

// A lightened filopodium's contacts are the pairs held at the step's start, within the alarm
// distance there (collision/contact_set.h): a step that moves it farther than that, less the
// gap kept, may have made a contact that only the next step sees. Counted, and said once.
void Simulation::Impl::count_fast_filopodia() {
  if (!contact_set) return;
  const double reach_um = scene.solver.alarm_distance_um - scene.solver.contact_distance_um;
  for (int f = 0; f < model.chain_count(); ++f) {
    const int id = index.filopodium(f);
    if (!contact_set->carries_all_pairs_of(id)) continue;
    const double moved_um = guard.farthest_motion_um(id);
    if (moved_um <= reach_um) continue;
    ++record.fast_filopodia;
    if (warned_fast) continue;
    char moved[32];
    std::snprintf(moved, sizeof moved, "%.3g um", moved_um);
    log_warning("step " + std::to_string(step) + ": " + index.name(id) +
                ", lightened (solver.filopodium_min_damping_ratio), moved " + moved +
                " in one step, more than solver.alarm_distance less contact_distance: a "
                "contact it made within the step may be seen only by the next; later such "
                "steps are only counted (run.json fast_filopodium_steps)");
    warned_fast = true;
  }
}

// The step's contacts at the free positions (collision/contact_set.h).
void Simulation::Impl::measure_contacts() {
  if (!contact_set) return;
  hand_positions_to_detection();
  contacts = &contact_set->measure();
}

Simulation::Simulation(const Scene& scene, const Geometry& geometry)
    : impl_(std::make_unique<Impl>(scene, geometry)) {}

Simulation::~Simulation() = default;

const StepRecord& Simulation::step() {
  Impl& s = *impl_;
  ++s.step;
  s.record = StepRecord::at(s.time());
  s.drive();
  s.guard.remember(s.model);
  s.free_motions_and_hold();
  Stopwatch clock;
  s.measure_contacts();
  s.record.ms_detection += 1e3 * clock.seconds();
  clock.restart();
  s.make_rows();
  if (!s.rows.empty()) s.record_response(s.solve_rows());
  s.record.ms_response = 1e3 * clock.seconds();
  // The step's end counts as dynamics: the motion guard, and the bodies' element state at the
  // new positions (rotations, forces), which the energies read and the next free motion reuses.
  clock.restart();
  s.guard.check(s.model, s.step, s.scene.solver.max_step_motion_um,
                [&s](int id) { return s.index.name(id); });
  s.count_fast_filopodia();
  s.finish_record();
  s.record.ms_dynamics += 1e3 * clock.seconds();
  s.totals.add(s.record, s.scene.solver.max_iterations, s.model.body_count());
  return s.record;
}

const StepRecord& Simulation::last_step() const { return impl_->record; }
const MechanicsTotals& Simulation::totals() const { return impl_->totals; }

Frame Simulation::frame(int index) const {
  const Impl& s = *impl_;
  Frame f;
  f.index = index;
  const StepTime t = s.time();
  f.time_s = t.time_s();
  for (int c = 0; c < s.model.body_count(); ++c) {
    f.body_positions.push_back(s.model.body(c).positions());
    f.core_centers_um.push_back(
        s.trajectories[static_cast<std::size_t>(c)].at_frame(t.frame_time()));
  }
  for (int i = 0; i < s.model.chain_count(); ++i) {
    f.filopodium_positions.push_back(s.model.chain(i).positions());
    f.filopodium_rotations.push_back(s.model.chain(i).rotations());
    f.tip_forces_pn.push_back(s.tip_forces[static_cast<std::size_t>(i)].force_reported_at(index));
  }
  return f;
}

std::vector<PairContacts> Simulation::contact_pairs() const {
  const Impl& s = *impl_;
  std::map<std::pair<int, int>, PairContacts> pairs;
  const double h = s.scene.info.time_step_s;
  for (std::size_t r = 0; r < s.rows.size(); ++r) {
    if (s.rows[r].source < 0) continue;
    const Contact& c = (*s.contacts)[static_cast<std::size_t>(s.rows[r].source)];
    const auto row = static_cast<Eigen::Index>(r);
    PairContacts& p = pairs[{c.a.component, c.b.component}];
    if (p.rows == 0) {
      p.pair_class = to_string(c.pair_class);
      p.a = s.index.name(c.a.component);
      p.b = s.index.name(c.b.component);
      p.min_gap_um = INFINITY;
    }
    ++p.rows;
    if (s.impulse.size() > row) p.total_force_pn += s.impulse[row] / h;
    const double gap = s.violation_after.size() > row
                           ? s.violation_after[row] + s.scene.solver.contact_distance_um
                           : c.gap_um;
    p.min_gap_um = std::min(p.min_gap_um, gap);
  }
  std::vector<PairContacts> out;
  for (auto& [key, p] : pairs) out.push_back(std::move(p));
  return out;
}

const std::vector<Contact>& Simulation::last_contacts() const { return *impl_->contacts; }

const std::vector<Eigen::Index>& Simulation::core_nodes(int cell_index) const {
  return impl_->model.body(cell_index).core_nodes();
}

int Simulation::mass_floored_nodes(int cell_index) const {
  return impl_->model.body(cell_index).mass_floored_nodes();
}

int Simulation::mass_floored_nodes_of_filopodium(int f) const {
  return static_cast<int>(impl_->model.chain(f).mass_floored_nodes());
}

Relaxation Simulation::relaxation() const { return filosim::relaxation(impl_->model); }

VecX Simulation::von_mises_stress(int cell_index) const {
  return impl_->model.body(cell_index).von_mises_stress();
}

void Simulation::save_run_state(StateWriter& out) const { out(*impl_); }
void Simulation::restore_run_state(StateReader& in) { in(*impl_); }

bool Simulation::has_detection() const { return impl_->contact_set != nullptr; }
bool Simulation::has_response() const { return !impl_->roots.empty() || has_detection(); }

}  // namespace filosim
