// Infeasible steps are detected and named (docs/architecture.md, "Response"), feasible ones are not
// flagged, whatever the solver's trouble. Mechanical cases go through Compliance with test
// components; random cases have an infeasibility planted by construction (Farkas: a d ≥ 0 on the
// contacts with W d = 0 and qᵀd < 0), which the enumeration confirms independently.
#include <gtest/gtest.h>

#include <algorithm>

#include <memory>

#include "linear_test_component.h"
#include "mechanics/compliance.h"
#include "mechanics/pgs.h"
#include "random_lcp.h"
#include "support/lcp_enumeration.h"

namespace filosim {
namespace {

using test::LinearTestComponent;

constexpr double kStep = 0.01;
constexpr double kContactDistance = 0.01;

// Beads of one DoF each on a line (a filopodium node squeezed between bodies, in 1D), with a
// spring to their rest position, after their free motion (at rest: x_free = 0).
struct Line {
  std::vector<std::unique_ptr<LinearTestComponent>> beads;
  std::vector<Component*> components;
  std::vector<ConstraintRow> rows;

  explicit Line(const std::vector<double>& stiffness) {
    for (double k : stiffness) {
      beads.push_back(
          std::make_unique<LinearTestComponent>(VecX::Constant(1, 1e-3), MatX::Constant(1, 1, k)));
      components.push_back(beads.back().get());
      EXPECT_EQ(beads.back()->free_motion(), StepStatus::ok);
    }
  }
  // Contact: bead `a` (or a kinematic wall when a < 0, at position `wall_a`) left of bead `b`
  // (or a wall when b < 0), with the given free gap.
  void contact(int a, int b, double gap) {
    ConstraintRow row;
    if (a >= 0) row.entries.push_back({a, 0, -1.0});
    if (b >= 0) row.entries.push_back({b, 0, 1.0});
    row.free_violation = gap - kContactDistance;
    rows.push_back(row);
  }
  LcpProblem problem() const {
    const Compliance c(rows, components, kStep);
    return make_lcp_problem(rows, c.matrix());
  }
};

PgsSettings settings() {
  PgsSettings s;
  s.contact_distance_um = kContactDistance;
  s.max_iterations = 1000;
  return s;
}

TEST(PgsInfeasible, BeadTrappedBetweenTwoDrivenWalls) {
  for (double room : {0.015, 0.025}) {  // room between the walls; 2 contact distances = 0.02
    Line line({50.0});
    line.contact(-1, 0, room / 2);
    line.contact(0, -1, room / 2);
    VecX lambda;
    const PgsResult res = solve_pgs(line.problem(), settings(), lambda);
    if (room < 2 * kContactDistance) {
      ASSERT_EQ(res.outcome, PgsOutcome::infeasible) << to_string(res.outcome);
      EXPECT_EQ(res.involved_rows, (std::vector<Eigen::Index>{0, 1}));
      EXPECT_EQ(components_of(line.rows, res.involved_rows), std::vector<int>{0});
      EXPECT_NEAR(res.certificate.unavoidable_residual_um, (2 * kContactDistance - room) / 2,
                  1e-12);
      std::printf("    trapped (room %.3f µm): infeasible after %d sweeps, rows 0 1\n", room,
                  res.iterations);
    } else {
      ASSERT_EQ(res.outcome, PgsOutcome::converged) << to_string(res.outcome);
      EXPECT_LE(res.residual_um, settings().threshold_um());
    }
  }
}

TEST(PgsInfeasible, TwoBeadsBetweenWallsNameBothComponents) {
  for (double room : {0.028, 0.032}) {  // three contact distances = 0.03
    Line line({50.0, 80.0});
    line.contact(-1, 0, room / 3);
    line.contact(0, 1, room / 3);
    line.contact(1, -1, room / 3);
    VecX lambda;
    const PgsResult res = solve_pgs(line.problem(), settings(), lambda);
    if (room < 3 * kContactDistance) {
      ASSERT_EQ(res.outcome, PgsOutcome::infeasible) << to_string(res.outcome);
      EXPECT_EQ(res.involved_rows, (std::vector<Eigen::Index>{0, 1, 2}));
      EXPECT_EQ(components_of(line.rows, res.involved_rows), (std::vector<int>{0, 1}));
    } else {
      EXPECT_EQ(res.outcome, PgsOutcome::converged) << to_string(res.outcome);
    }
    const ExactLcpSolution exact = solve_lcp_by_enumeration(line.problem());
    EXPECT_EQ(exact.solvable, room >= 3 * kContactDistance);
  }
}

TEST(PgsInfeasible, ContactWithoutFreeDegreesOfFreedom) {
  // A row whose every DoF is kinematic (a core against a wall): W has nothing on it.
  for (double gap : {0.004, 0.02}) {
    Line line({50.0});
    line.contact(-1, 0, 0.005);
    line.contact(-1, -1, gap);
    VecX lambda;
    const PgsResult res = solve_pgs(line.problem(), settings(), lambda);
    if (gap < kContactDistance) {
      ASSERT_EQ(res.outcome, PgsOutcome::infeasible);
      EXPECT_EQ(res.iterations, 0);
      EXPECT_EQ(res.involved_rows, std::vector<Eigen::Index>{1});
    } else {
      ASSERT_EQ(res.outcome, PgsOutcome::converged);
      EXPECT_EQ(lambda[1], 0);
    }
  }
}

TEST(PgsInfeasible, RedundantEqualityRowsThatDisagree) {
  for (bool as_block : {true, false}) {
    for (double second : {0.02, 0.01}) {  // the first row asks for 0.01
      Line line({50.0});
      for (double target : {0.01, second}) {
        ConstraintRow row;
        row.kind = ConstraintKind::equality;
        row.block = as_block ? 0 : -1;
        row.entries = {{0, 0, 1.0}};
        row.free_violation = -target;
        line.rows.push_back(row);
      }
      VecX lambda;
      const PgsResult res = solve_pgs(line.problem(), settings(), lambda);
      if (second != 0.01) {
        ASSERT_EQ(res.outcome, PgsOutcome::infeasible) << as_block;
        EXPECT_EQ(res.involved_rows, (std::vector<Eigen::Index>{0, 1}));
        if (as_block) {  // the block's own null space shows it
          EXPECT_EQ(res.iterations, 0);
        }
      } else {
        EXPECT_EQ(res.outcome, PgsOutcome::converged) << as_block;
      }
    }
  }
}

// Walls that do give (stiff springs) make the squeeze feasible but need an impulse of order
// deficit / compliance of the walls, and Gauss–Seidel alone crawls (the two rows' correlation is
// 1 − 1e-6). Plain PGS reports that as non-convergence with the certificate's lower bound on the
// impulse, and as infeasible given an impulse limit below that bound; with subspace steps (the
// default) it is solved.
TEST(PgsInfeasible, ImpulseLimitTurnsAHopelessSqueezeIntoAReport) {
  Line line({50.0, 5e7, 5e7});  // bead, left wall, right wall
  line.contact(1, 0, 0.0075);
  line.contact(0, 2, 0.0075);
  const LcpProblem p = line.problem();
  const ExactLcpSolution exact = solve_lcp_by_enumeration(p);
  ASSERT_TRUE(exact.solvable);
  const double needed = exact.impulse.cwiseAbs().maxCoeff();

  PgsSettings plain = settings();
  plain.subspace_interval = 0;
  VecX lambda;
  const PgsResult stalled = solve_pgs(p, plain, lambda);
  EXPECT_EQ(stalled.outcome, PgsOutcome::max_iterations);
  EXPECT_GT(stalled.residual_um, settings().threshold_um());
  EXPECT_GT(stalled.certificate.impulse_lower_bound, 0);
  EXPECT_LE(stalled.certificate.impulse_lower_bound, needed);  // a true lower bound

  PgsSettings limited = plain;
  limited.impulse_limit = 0.5 * stalled.certificate.impulse_lower_bound;
  VecX lambda2;
  const PgsResult flagged = solve_pgs(p, limited, lambda2);
  EXPECT_EQ(flagged.outcome, PgsOutcome::infeasible);
  EXPECT_EQ(flagged.involved_rows, (std::vector<Eigen::Index>{0, 1}));

  VecX lambda3;
  const PgsResult solved = solve_pgs(p, settings(), lambda3);
  EXPECT_EQ(solved.outcome, PgsOutcome::converged);
  EXPECT_NEAR(lambda3.cwiseAbs().maxCoeff(), needed, 1e-9 * needed);
  std::printf(
      "    squeeze needing λ = %.3g pN·s: plain PGS %d sweeps without convergence, bound"
      " %.3g, with a limit infeasible after %d; with subspace steps solved in %d\n",
      needed, stalled.iterations, stalled.certificate.impulse_lower_bound, flagged.iterations,
      solved.iterations);
}

// The same squeeze solved (subspace steps), against a limit: a solution that needs more than
// the limit on some row is infeasible within it, naming those rows, whatever certificate the
// sweeps saw; under a limit above it, the same solve converges.
TEST(PgsInfeasible, ASolutionBeyondTheImpulseLimitIsInfeasibleWithinIt) {
  Line line({50.0, 5e7, 5e7});
  line.contact(1, 0, 0.0075);
  line.contact(0, 2, 0.0075);
  const LcpProblem p = line.problem();
  const double needed = solve_lcp_by_enumeration(p).impulse.cwiseAbs().maxCoeff();
  const auto solve_within = [&](double limit, VecX& lambda) {
    PgsSettings s = settings();
    s.impulse_limit = limit;
    return solve_pgs(p, s, lambda);
  };

  VecX lambda;
  const PgsResult flagged = solve_within(0.5 * needed, lambda);
  EXPECT_EQ(flagged.outcome, PgsOutcome::infeasible);
  EXPECT_TRUE(flagged.beyond_impulse_limit);
  EXPECT_EQ(flagged.involved_rows, (std::vector<Eigen::Index>{0, 1}));
  EXPECT_NEAR(lambda.cwiseAbs().maxCoeff(), needed, 1e-9 * needed);  // λ is the solution

  VecX lambda2;
  const PgsResult solved = solve_within(2 * needed, lambda2);
  EXPECT_EQ(solved.outcome, PgsOutcome::converged);
  EXPECT_FALSE(solved.beyond_impulse_limit);
}

// m rows, 2 equality + 6 contacts; d ≥ 0 on the contacts, supported on 3 random rows, is the
// only null direction of W (B = (I − d dᵀ/|d|²) B₀ with B₀: m × (m + 4), so that W is
// otherwise well conditioned), and qᵀd < 0.
struct PlantedInfeasible {
  LcpProblem problem;
  std::vector<Eigen::Index> support;
};

PlantedInfeasible planted_infeasible(RandomStream& r) {
  const Eigen::Index m = 8;
  std::vector<ConstraintKind> kinds(m, ConstraintKind::contact);
  kinds[0] = kinds[1] = ConstraintKind::equality;
  PlantedInfeasible out;
  VecX d = VecX::Zero(m);
  while (out.support.size() < 3) {
    const Eigen::Index i = r.uniform_int(0, m - 1);
    if (d[i] != 0) continue;
    d[i] = kinds[i] == ConstraintKind::contact ? r.uniform(0.5, 1.5) : r.uniform(-1.5, 1.5);
    out.support.push_back(i);
  }
  std::sort(out.support.begin(), out.support.end());
  MatX b0(m, m + 4);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j < m + 4; ++j) b0(i, j) = r.normal();
  }
  const MatX proj = MatX::Identity(m, m) - d * d.transpose() / d.squaredNorm();
  const MatX b = proj * b0;
  const MatX w = 1e-3 * b * b.transpose() / double(m);
  VecX q(m);
  for (Eigen::Index i = 0; i < m; ++i) q[i] = r.uniform(-0.03, 0.03);
  q -= (q.dot(d) + 0.01) / d.squaredNorm() * d;  // qᵀd = −0.01
  out.problem = test::dense_lcp(w, q, kinds);
  return out;
}

TEST(PgsInfeasible, PlantedRandomInfeasibilityIsFoundWithItsRows) {
  RandomStream root(41);
  int sweeps_max = 0;
  for (int n = 0; n < 30; ++n) {
    RandomStream r = root.child("problem", static_cast<std::uint64_t>(n));
    const PlantedInfeasible planted = planted_infeasible(r);
    EXPECT_FALSE(solve_lcp_by_enumeration(planted.problem).solvable) << n;
    PgsSettings s = settings();
    s.max_iterations = 5000;
    VecX lambda;
    const PgsResult res = solve_pgs(planted.problem, s, lambda);
    EXPECT_EQ(res.outcome, PgsOutcome::infeasible) << n << ": " << to_string(res.outcome);
    EXPECT_EQ(res.involved_rows, planted.support) << n;
    sweeps_max = std::max(sweeps_max, res.iterations);
  }
  std::printf("    30 planted infeasible problems: detected within %d sweeps\n", sweeps_max);
}

TEST(PgsInfeasible, FeasibleProblemsAreNeverFlaggedEvenWhenStalled) {
  RandomStream root(42);
  int stalled = 0;
  for (int n = 0; n < 200; ++n) {
    RandomStream r = root.child("problem", static_cast<std::uint64_t>(n));
    test::LcpShape shape;
    shape.contacts = 8;
    shape.equality_blocks = {3};
    shape.rank = static_cast<int>(r.uniform_int(3, 12));  // redundant and singular W included
    const test::PlantedLcp planted = test::planted_lcp(r, shape);
    PgsSettings s = settings();
    s.max_iterations = 30;
    s.check_interval = 3;
    VecX lambda;
    const PgsResult res = solve_pgs(planted.problem, s, lambda);
    EXPECT_NE(res.outcome, PgsOutcome::infeasible) << n;
    stalled += res.outcome == PgsOutcome::max_iterations;
  }
  std::printf("    200 feasible problems stopped after 30 sweeps: %d unconverged, none flagged\n",
              stalled);
}

}  // namespace
}  // namespace filosim
