#include "mechanics/pgs.h"

#include "mechanics/pgs_subspace.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <unordered_map>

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

using Sparse = Eigen::SparseMatrix<double>;

// One Gauss–Seidel unit: a contact row, a lone equality row or an equality block.
struct Unit {
  std::vector<Eigen::Index> rows;  ///< ascending
  bool contact = false;
  MatX inverse;  ///< pseudo-inverse of the diagonal block W_BB, taken in the scaled space
  std::vector<VecX> null_directions;  ///< physical directions over `rows` with W_BB d = 0
};

std::vector<Unit> group_units(const LcpProblem& p) {
  std::vector<Unit> units;
  std::unordered_map<int, std::size_t> unit_of_block;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const bool contact = p.kinds[i] == ConstraintKind::contact;
    if (!contact && p.blocks[i] >= 0) {
      auto [it, inserted] = unit_of_block.try_emplace(p.blocks[i], units.size());
      if (inserted) units.emplace_back();
      units[it->second].rows.push_back(i);
    } else {
      units.emplace_back();
      units.back().rows.push_back(i);
      units.back().contact = contact;
    }
  }
  return units;
}

MatX diagonal_block(const Sparse& w, const std::vector<Eigen::Index>& rows) {
  const auto b = static_cast<Eigen::Index>(rows.size());
  MatX block = MatX::Zero(b, b);
  for (Eigen::Index l = 0; l < b; ++l) {
    for (Sparse::InnerIterator it(w, rows[l]); it; ++it) {
      const auto pos = std::lower_bound(rows.begin(), rows.end(), it.row());
      if (pos != rows.end() && *pos == it.row()) block(pos - rows.begin(), l) = it.value();
    }
  }
  return block;
}

// The pseudo-inverse and null space of W_BB in the scaled space (unit diagonal), mapped back:
// W_BB⁺ = D (D W_BB D)⁺ D. A row without compliance (W_ii ≤ 0) is a null direction by itself.
void factor_unit(Unit& u, const Sparse& w, double rank_tolerance) {
  const MatX block = diagonal_block(w, u.rows);
  const Eigen::Index b = block.rows();
  VecX scale(b);
  for (Eigen::Index k = 0; k < b; ++k) {
    scale[k] = block(k, k) > 0 ? 1 / std::sqrt(block(k, k)) : 0;
  }
  const MatX scaled = scale.asDiagonal() * block * scale.asDiagonal();
  Eigen::SelfAdjointEigenSolver<MatX> eig(scaled);
  MatX pinv = MatX::Zero(b, b);
  for (Eigen::Index k = 0; k < b; ++k) {
    const double ev = eig.eigenvalues()[k];
    const VecX v = eig.eigenvectors().col(k);
    if (ev > rank_tolerance) {
      pinv += v * v.transpose() / ev;
    } else {
      VecX d(b);
      for (Eigen::Index j = 0; j < b; ++j) d[j] = scale[j] > 0 ? scale[j] * v[j] : v[j];
      u.null_directions.push_back(d);
    }
  }
  u.inverse = scale.asDiagonal() * pinv * scale.asDiagonal();
}

// δ += W[:, i] Δ.
void add_column(const Sparse& w, Eigen::Index i, double delta, VecX& violation) {
  for (Sparse::InnerIterator it(w, i); it; ++it) violation[it.row()] += it.value() * delta;
}

void sweep(const std::vector<Unit>& units, const Sparse& w, double omega, VecX& impulse,
           VecX& violation) {
  for (const Unit& u : units) {
    if (u.rows.size() == 1) {
      const Eigen::Index i = u.rows[0];
      const double g = u.inverse(0, 0);
      if (g == 0) continue;
      double updated = impulse[i] - omega * g * violation[i];
      if (u.contact) updated = std::max(updated, 0.0);
      const double delta = updated - impulse[i];
      if (delta == 0) continue;
      impulse[i] = updated;
      add_column(w, i, delta, violation);
      continue;
    }
    const auto b = static_cast<Eigen::Index>(u.rows.size());
    VecX local(b);
    for (Eigen::Index k = 0; k < b; ++k) local[k] = violation[u.rows[k]];
    const VecX delta = -omega * (u.inverse * local);
    for (Eigen::Index k = 0; k < b; ++k) {
      impulse[u.rows[k]] += delta[k];
      add_column(w, u.rows[k], delta[k], violation);
    }
  }
}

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

}  // namespace

PgsResult solve_pgs(const LcpProblem& problem, const PgsSettings& settings, VecX& impulse) {
  const Eigen::Index m = problem.size();
  if (impulse.size() == 0) impulse = VecX::Zero(m);
  check_settings(problem, settings, impulse);
  for (Eigen::Index i = 0; i < m; ++i) {
    if (problem.kinds[i] == ConstraintKind::contact && impulse[i] < 0) impulse[i] = 0;
  }

  PgsResult result;
  auto finish = [&](PgsOutcome outcome, const VecX& violation) {
    const WorstResidual worst = worst_residual(problem, violation, impulse);
    if (std::isnan(worst.residual)) outcome = PgsOutcome::not_finite;
    result.outcome = outcome;
    result.residual_um = worst.residual;
    result.worst_row = worst.row;
    result.roundoff_um = violation_roundoff_um(problem, impulse);
    if (outcome == PgsOutcome::infeasible) result.involved_rows = result.certificate.rows;
    if (outcome == PgsOutcome::not_finite && result.involved_rows.empty()) {
      result.involved_rows = rows_not_finite(impulse, violation);
    }
    return result;
  };

  result.involved_rows = non_finite_rows(problem, impulse);
  if (!result.involved_rows.empty()) {
    result.initial_residual_um = std::numeric_limits<double>::quiet_NaN();
    return finish(PgsOutcome::not_finite, violations(problem, impulse));
  }

  const Sparse& w = problem.compliance;
  const double threshold = settings.threshold_um();
  const CertificateSettings certify{threshold, settings.null_tolerance, settings.impulse_limit};
  std::vector<Unit> units = group_units(problem);
  for (Unit& u : units) factor_unit(u, w, settings.block_rank_tolerance);

  // Converged: the residual at the exact δ, plus the rounding error of δ itself, within τ.
  auto certified = [&](const VecX& violation) {
    const double residual = worst_residual(problem, violation, impulse).residual;
    return residual <= threshold && residual + violation_roundoff_um(problem, impulse) <= threshold;
  };

  VecX violation = violations(problem, impulse);
  result.initial_residual_um = worst_residual(problem, violation, impulse).residual;
  if (certified(violation)) return finish(PgsOutcome::converged, violation);

  // Directions in which W is singular on its own diagonal blocks (PSD: then W d = 0): if q
  // pushes along one, no sweep can help.
  for (const Unit& u : units) {
    for (const VecX& local : u.null_directions) {
      VecX d = VecX::Zero(m);
      for (std::size_t k = 0; k < u.rows.size(); ++k) d[u.rows[k]] = local[k];
      result.certificate = evaluate_certificate(problem, d, certify);
      if (result.certificate.proves_infeasible) return finish(PgsOutcome::infeasible, violation);
    }
  }

  // The certificate reads the growth of λ over a window of sweeps; a subspace step restarts it.
  VecX snapshot = impulse;
  int window = 0;
  SubspaceSchedule schedule(problem, impulse, settings.subspace_interval);
  for (int k = 1; k <= settings.max_iterations; ++k) {
    sweep(units, w, settings.relaxation, impulse, violation);
    result.iterations = k;
    ++window;
    bool exact = k % settings.check_interval == 0;
    if (exact) violation = violations(problem, impulse);
    double residual = worst_residual(problem, violation, impulse).residual;
    if (std::isnan(residual)) return finish(PgsOutcome::not_finite, violation);
    if (residual <= threshold) {
      if (!exact) violation = violations(problem, impulse);  // the incremental δ drifts
      exact = true;
      if (certified(violation)) return finish(PgsOutcome::converged, violation);
    }
    if (schedule.due(problem, impulse, k)) {
      if (!exact) violation = violations(problem, impulse);
      residual = worst_residual(problem, violation, impulse).residual;
      const SubspaceStep step = subspace_step(problem, threshold, impulse, violation);
      result.subspace_iterations += step.cg_iterations;
      if (step.accepted) {
        ++result.subspace_steps;
        if (!violation.allFinite()) return finish(PgsOutcome::not_finite, violation);
        if (certified(violation)) return finish(PgsOutcome::converged, violation);
        snapshot = impulse;
        window = 0;
      }
      fprintf(stderr, "  k=%d step acc=%d cg=%d before=%.3e after=%.3e\n", k, step.accepted,
              step.cg_iterations, residual, worst_residual(problem, violation, impulse).residual);
      schedule.report(residual, worst_residual(problem, violation, impulse).residual);
    }
    if (window >= settings.check_interval) {
      // λ growing along d while δ stalls: the signature of an unbounded problem.
      result.certificate = evaluate_certificate(problem, impulse - snapshot, certify);
      if (result.certificate.proves_infeasible) return finish(PgsOutcome::infeasible, violation);
      snapshot = impulse;
      window = 0;
    }
  }
  violation = violations(problem, impulse);
  if (snapshot != impulse) {
    result.certificate = evaluate_certificate(problem, impulse - snapshot, certify);
    if (result.certificate.proves_infeasible) return finish(PgsOutcome::infeasible, violation);
  }
  return finish(PgsOutcome::max_iterations, violation);
}

}  // namespace filosim
