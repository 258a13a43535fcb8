#include "sim/step_record.h"

#include <algorithm>

namespace filosim {

void MechanicsTotals::add(const StepRecord& r, int max_iterations, int bodies) {
  ++steps;
  body_steps += bodies;
  body_cg_iterations_sum += r.body_cg_iterations;
  body_factorizations += r.body_factorizations;
  contact_rows_total += r.contact_rows;
  deferred_rows_total += r.deferred_rows;
  steps_resolved += r.response_rounds > 1;
  seconds_dynamics += r.ms_dynamics / 1e3;
  seconds_detection += r.ms_detection / 1e3;
  seconds_response += r.ms_response / 1e3;
  max_penetration_um = std::max(max_penetration_um, r.max_penetration_um);
  max_attachment_error_um = std::max(max_attachment_error_um, r.max_attachment_error_um);
  pgs_iterations_sum += r.pgs_iterations;
  pgs_iterations_max = std::max(pgs_iterations_max, r.pgs_iterations);
  steps_at_max_iterations +=
      !r.pgs_converged && !r.infeasible && r.pgs_iterations >= max_iterations;
  infeasible_steps += r.infeasible;
  epa_contacts += r.epa_contacts;
  fast_filopodium_steps += r.fast_filopodia > 0;
}

}  // namespace filosim
