#include "mechanics/pgs.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "mechanics/pgs_subspace.h"
#include "mechanics/pgs_sweep.h"

namespace filosim {

const char* to_string(PgsOutcome o) {
  switch (o) {
    case PgsOutcome::converged: return "converged";
    case PgsOutcome::max_iterations: return "not converged (max_iterations)";
    case PgsOutcome::infeasible: return "infeasible";
    case PgsOutcome::not_finite: return "NaN or Inf";
  }
  return "?";
}

namespace {

void check_settings(const LcpProblem& p, const PgsSettings& s, const VecX& impulse) {
  if (!(s.tolerance > 0) || !(s.contact_distance_um > 0) || s.max_iterations < 0 ||
      !(s.relaxation > 0 && s.relaxation < 2) || s.check_interval < 1 || s.subspace_interval < 0 ||
      !(s.null_tolerance >= 0) || !(s.block_rank_tolerance >= 0) || !(s.impulse_limit > 0)) {
    throw std::invalid_argument("solve_pgs: settings out of range");
  }
  if (impulse.size() != p.size()) {
    throw std::invalid_argument("solve_pgs: the starting impulse has " +
                                std::to_string(impulse.size()) + " entries for " +
                                std::to_string(p.size()) + " rows");
  }
}

// The rows whose impulse exceeds the limit (|λ_i| / s_i > limit), ascending.
std::vector<Eigen::Index> rows_over(const LcpProblem& p, const VecX& impulse, double limit) {
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (std::abs(impulse[i]) / p.residual_scale[i] > limit) rows.push_back(i);
  }
  return rows;
}

std::vector<Eigen::Index> rows_not_finite(const VecX& impulse, const VecX& violation) {
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < impulse.size(); ++i) {
    if (!std::isfinite(impulse[i]) || !std::isfinite(violation[i])) rows.push_back(i);
  }
  return rows;
}

// When to take a subspace step: as soon as a sweep leaves the set of pressed contacts as it
// was (the sweeps have settled which rows are active) and that set has not been tried yet, and
// in any case every `interval` sweeps. A step that does not at least halve the best residual so
// far doubles the interval (and is needed before the settled trigger fires again): on an
// infeasible problem the steps die out, leaving the sweeps' steady growth of λ for the
// certificate to read.
class SubspaceSchedule {
 public:
  SubspaceSchedule(const LcpProblem& p, const VecX& impulse, int interval)
      : interval_(interval), pressed_(pressed(p, impulse)) {}

  bool due(const LcpProblem& p, const VecX& impulse, int sweep) {
    if (interval_ == 0) return false;
    std::vector<char> now = pressed(p, impulse);
    const bool settled = now == pressed_ && (!tried_ || now != tried_set_);
    pressed_ = std::move(now);
    const int since = sweep - last_try_;
    if (!(settled && since >= backoff_) && since < interval_) return false;
    tried_ = true;
    tried_set_ = pressed_;
    last_try_ = sweep;
    return true;
  }

  /// The outcome of the step just taken: the worst residual before and after.
  void report(double before, double after) {
    best_ = std::min(best_, before);
    if (after <= 0.5 * best_) {
      best_ = after;
      return;
    }
    interval_ = interval_ > (1 << 20) ? interval_ : 2 * interval_;
    backoff_ = interval_;
  }

 private:
  static std::vector<char> pressed(const LcpProblem& p, const VecX& impulse) {
    std::vector<char> out(static_cast<std::size_t>(p.size()));
    for (Eigen::Index i = 0; i < p.size(); ++i) out[i] = impulse[i] > 0;
    return out;
  }

  int interval_;
  int backoff_ = 1;  ///< sweeps the settled trigger waits after the last step
  std::vector<char> pressed_, tried_set_;
  bool tried_ = false;
  int last_try_ = 0;
  double best_ = std::numeric_limits<double>::infinity();
};

// One solve: λ and δ = q + Wλ, the units, and the report being filled. Each stage returns an
// outcome when the solve is over.
class PgsRun {
 public:
  PgsRun(const LcpProblem& problem, const PgsSettings& settings, VecX& impulse)
      : p_(problem),
        s_(settings),
        impulse_(impulse),
        threshold_(settings.threshold_um()),
        certify_{threshold_, settings.null_tolerance, settings.impulse_limit},
        schedule_(problem, impulse, settings.subspace_interval) {}

  PgsResult run() {
    if (auto done = start()) return finish(*done);
    for (int k = 1; work() < s_.max_iterations; ++k) {
      if (auto done = iterate(k)) return finish(*done);
    }
    violation_ = violations(p_, impulse_);
    // The last window's growth, then the whole solve's: subspace jumps restart the window, and
    // where λ climbs through many of them only the whole climb shows its direction.
    if (snapshot_ != impulse_ && proves_infeasible(impulse_ - snapshot_)) {
      return finish(PgsOutcome::infeasible);
    }
    if (start_ != impulse_ && proves_infeasible(impulse_ - start_)) {
      return finish(PgsOutcome::infeasible);
    }
    return finish(PgsOutcome::max_iterations);
  }

 private:
  using Outcome = std::optional<PgsOutcome>;

  // Inputs that are not finite, a start that is already a solution, and equality blocks whose
  // own null space q pushes along (PSD: W_BB z = 0 implies W z = 0; no sweep can help).
  Outcome start() {
    result_.involved_rows = non_finite_rows(p_, impulse_);
    if (!result_.involved_rows.empty()) {
      violation_ = violations(p_, impulse_);
      result_.initial_residual_um = std::numeric_limits<double>::quiet_NaN();
      return PgsOutcome::not_finite;
    }
    units_ = make_gauss_seidel_units(p_, s_.block_rank_tolerance);
    violation_ = violations(p_, impulse_);
    result_.initial_residual_um = residual();
    if (certified()) return PgsOutcome::converged;
    for (const GaussSeidelUnit& u : units_) {
      for (const VecX& local : u.null_directions) {
        VecX d = VecX::Zero(p_.size());
        for (std::size_t k = 0; k < u.rows.size(); ++k) d[u.rows[k]] = local[k];
        if (proves_infeasible(d)) return PgsOutcome::infeasible;
      }
    }
    snapshot_ = impulse_;
    start_ = impulse_;
    return std::nullopt;
  }

  Outcome iterate(int k) {
    gauss_seidel_sweep(units_, p_.compliance, s_.relaxation, impulse_, violation_);
    result_.iterations = k;
    ++window_;
    bool exact = k % s_.check_interval == 0;
    if (exact) violation_ = violations(p_, impulse_);
    const double r = residual();
    if (std::isnan(r)) return PgsOutcome::not_finite;
    if (r <= threshold_) {
      if (!exact) violation_ = violations(p_, impulse_);  // the incremental δ drifts
      exact = true;
      if (certified()) return PgsOutcome::converged;
    }
    if (schedule_.due(p_, impulse_, k)) {
      if (!exact) violation_ = violations(p_, impulse_);
      if (auto done = subspace()) return done;
    }
    if (window_ >= s_.check_interval) {
      // λ growing along d while δ stalls: the signature of an unbounded problem.
      if (proves_infeasible(impulse_ - snapshot_)) return PgsOutcome::infeasible;
      snapshot_ = impulse_;
      window_ = 0;
    }
    return std::nullopt;
  }

  Outcome subspace() {
    const double before = residual();
    const SubspaceStep step =
        subspace_step(p_, threshold_, s_.max_iterations - work(), impulse_, violation_);
    result_.subspace_iterations += step.cg_iterations;
    if (step.accepted) {
      ++result_.subspace_steps;
      if (!violation_.allFinite()) return PgsOutcome::not_finite;
      if (certified()) return PgsOutcome::converged;
      snapshot_ = impulse_;  // the growth window restarts after a jump
      window_ = 0;
    }
    schedule_.report(before, residual());
    return std::nullopt;
  }

  double residual() const { return worst_residual(p_, violation_, impulse_).residual; }
  // The sweep limit bounds the work: a subspace CG iteration costs about one sweep.
  int work() const { return result_.iterations + result_.subspace_iterations; }

  // Converged: the residual at the exact δ, plus the rounding error of δ itself, within τ.
  bool certified() const {
    const double r = residual();
    return r <= threshold_ && r + violation_roundoff_um(p_, impulse_) <= threshold_;
  }

  bool proves_infeasible(const VecX& direction) {
    result_.certificate = evaluate_certificate(p_, direction, certify_);
    return result_.certificate.proves_infeasible;
  }

  PgsResult finish(PgsOutcome outcome) {
    const WorstResidual worst = worst_residual(p_, violation_, impulse_);
    if (std::isnan(worst.residual)) outcome = PgsOutcome::not_finite;
    // A solution, or the best iterate, that needs more than the limit anywhere cannot be met
    // within it either.
    if (outcome == PgsOutcome::converged || outcome == PgsOutcome::max_iterations) {
      std::vector<Eigen::Index> over = rows_over(p_, impulse_, s_.impulse_limit);
      if (!over.empty()) {
        outcome = PgsOutcome::infeasible;
        result_.beyond_impulse_limit = true;
        result_.involved_rows = std::move(over);
      }
    }
    result_.outcome = outcome;
    result_.residual_um = worst.residual;
    result_.worst_row = worst.row;
    result_.roundoff_um = violation_roundoff_um(p_, impulse_);
    if (outcome == PgsOutcome::infeasible && result_.involved_rows.empty()) {
      result_.involved_rows = result_.certificate.rows;
    }
    if (outcome == PgsOutcome::not_finite && result_.involved_rows.empty()) {
      result_.involved_rows = rows_not_finite(impulse_, violation_);
    }
    return result_;
  }

  const LcpProblem& p_;
  const PgsSettings& s_;
  VecX& impulse_;
  const double threshold_;
  const CertificateSettings certify_;
  SubspaceSchedule schedule_;
  std::vector<GaussSeidelUnit> units_;
  VecX violation_;
  VecX snapshot_;   ///< λ at the start of the growth window
  VecX start_;      ///< λ where the sweeps began
  int window_ = 0;  ///< sweeps in the growth window
  PgsResult result_;
};

}  // namespace

PgsResult solve_pgs(const LcpProblem& problem, const PgsSettings& settings, VecX& impulse) {
  if (impulse.size() == 0) impulse = VecX::Zero(problem.size());
  check_settings(problem, settings, impulse);
  for (Eigen::Index i = 0; i < problem.size(); ++i) {
    if (problem.kinds[i] == ConstraintKind::contact && impulse[i] < 0) impulse[i] = 0;
  }
  return PgsRun(problem, settings, impulse).run();
}

}  // namespace filosim
