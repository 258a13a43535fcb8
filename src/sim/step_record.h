#pragma once
// What one mechanical step did (docs/outputs.md, steps.csv) and the run's totals (run.json
// "mechanics").
#include <string>
#include <vector>

namespace filosim {

/// Where step `step` (from 1) lies in the run, the same for both engines: it ends at time
/// step × h, leads to frame ceil(step / steps_per_frame), reaches frame time
/// step / steps_per_frame on the trajectories, and is driven by the tip forces of frame
/// (step − 1) / steps_per_frame, the frame it starts in.
struct StepTime {
  long step = 0;
  int steps_per_frame = 1;
  double time_step_s = 0.0;

  int frame() const { return static_cast<int>((step + steps_per_frame - 1) / steps_per_frame); }
  int frame_started_in() const { return static_cast<int>((step - 1) / steps_per_frame); }
  double frame_time() const { return static_cast<double>(step) / steps_per_frame; }
  double time_s() const { return static_cast<double>(step) * time_step_s; }
};

struct StepRecord {
  long step = 0;         ///< from 1
  int frame = 0;         ///< the frame the step leads to: ceil(step / steps_per_frame)
  double time_s = 0.0;   ///< at the end of the step
  int contact_rows = 0;  ///< Signorini rows (one per contact record)
  /// Contact rows left out of the step's final constraint problem, checked at its correction
  /// instead (sim/deferred_rows.h), and how many times the problem was solved (1 unless a
  /// deferred row was violated, or a solve with rows left out did not converge).
  int deferred_rows = 0;
  int response_rounds = 0;
  int equality_rows = 0;  ///< root rows
  int pgs_iterations = 0;
  double pgs_residual_um = 0.0;  ///< largest row residual at exit
  bool pgs_converged = true;
  bool infeasible = false;
  std::string infeasible_cells;          ///< names of the cells an infeasible step involves
  double max_penetration_um = 0.0;       ///< after the correction (linearised), >= 0
  double max_attachment_error_um = 0.0;  ///< exact, after the correction
  double total_normal_force_pn = 0.0;    ///< Σ λ/h over contacts
  double kinetic_energy = 0.0;           ///< [pN·µm]
  double elastic_energy = 0.0;           ///< [pN·µm]
  double ms_dynamics = 0.0;
  double ms_detection = 0.0;
  double ms_response = 0.0;
  int epa_contacts = 0;
  /// Bodies' free motion: conjugate-gradient iterations summed over the bodies (warped mode),
  /// and the bodies whose system matrix was factorised this step (every body in the exact
  /// mode; in the warped mode those whose iterations did not converge).
  int body_cg_iterations = 0;
  int body_factorizations = 0;
  /// Lightened filopodia (their contacts the pairs held at the step's start,
  /// collision/contact_set.h) that moved farther in the step than alarm_distance −
  /// contact_distance, so that a contact they made within it may be seen only by the next step.
  int fast_filopodia = 0;

  /// A record of step t with its step, frame and time set.
  static StepRecord at(const StepTime& t) {
    StepRecord r;
    r.step = t.step;
    r.frame = t.frame();
    r.time_s = t.time_s();
    return r;
  }
};

struct MechanicsTotals {
  long steps = 0;
  long contact_rows_total = 0;  ///< run.json contacts_total
  long deferred_rows_total = 0;
  long steps_resolved = 0;  ///< steps whose problem was solved more than once
  double max_penetration_um = 0.0;
  double max_attachment_error_um = 0.0;
  double pgs_iterations_sum = 0.0;
  int pgs_iterations_max = 0;
  long steps_at_max_iterations = 0;
  long infeasible_steps = 0;
  long epa_contacts = 0;
  long body_steps = 0;  ///< bodies × steps
  double body_cg_iterations_sum = 0.0;
  long body_factorizations = 0;
  long fast_filopodium_steps = 0;  ///< steps with fast_filopodia > 0
  /// Seconds of the run.json stages mechanics.dynamics, mechanics.detection, mechanics.response.
  double seconds_dynamics = 0.0;
  double seconds_detection = 0.0;
  double seconds_response = 0.0;

  void add(const StepRecord& r, int max_iterations, int bodies);
  double pgs_iterations_mean() const { return steps > 0 ? pgs_iterations_sum / steps : 0.0; }
  double body_cg_iterations_mean() const {
    return body_steps > 0 ? body_cg_iterations_sum / body_steps : 0.0;
  }
};

/// One row of contacts.csv: a pair of components in contact at the end of a frame.
struct PairContacts {
  std::string pair_class;  ///< body-body, body-filopodium, filopodium-filopodium, self, obstacle
  std::string a, b;        ///< cell<k>, cell<k>.fil<label>, obstacle<i>, walls
  int rows = 0;
  double total_force_pn = 0.0;
  double min_gap_um = 0.0;
};

}  // namespace filosim
