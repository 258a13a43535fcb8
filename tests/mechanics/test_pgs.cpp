// Projected Gauss–Seidel against the exact enumeration solver and against planted solutions
// (random_lcp.h): the δ of the solution is unique, so δ is compared always and λ only where W
// is nonsingular. Iteration counts are printed: they are the figures asked for.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <limits>

#include "mechanics/pgs.h"
#include "random_lcp.h"
#include "support/lcp_enumeration.h"

namespace filosim {
namespace {

using test::LcpShape;
using test::planted_lcp;

// The two modes: the default (sweeps with subspace steps) and plain PGS, the paper's method.
enum class Mode { with_subspace_steps, plain };
const char* name(Mode m) { return m == Mode::plain ? "plain PGS" : "PGS + subspace"; }

PgsSettings settings(int max_iterations = 20000, double tolerance = 1e-6,
                     Mode mode = Mode::with_subspace_steps) {
  PgsSettings s;  // the paper's tolerance 1e-6 × contact distance 0.01 µm
  s.max_iterations = max_iterations;
  s.tolerance = tolerance;
  if (mode == Mode::plain) s.subspace_interval = 0;
  return s;
}

// What any λ meeting the stopping rule guarantees about δ (a theorem, not a fit): with λ* exact,
// e = λ − λ*, complementarity gives eᵀWe = eᵀ(δ − δ*) ≤ τ (‖λ‖₁ + ‖λ*‖₁), and ‖We‖₂² ≤ ‖W‖₂ eᵀWe.
double violation_error_bound(const LcpProblem& p, const VecX& lambda, const VecX& exact,
                             double threshold) {
  const double norm_w =
      Eigen::SelfAdjointEigenSolver<MatX>(MatX(p.compliance)).eigenvalues().cwiseAbs().maxCoeff();
  return std::sqrt(norm_w * threshold * (lambda.lpNorm<1>() + exact.lpNorm<1>()));
}

struct Agreement {
  int max_iterations = 0;
  double iterations_sum = 0;
  double worst_delta_error = 0;   ///< max |δ_pgs − δ_exact| [µm]
  double worst_lambda_error = 0;  ///< max |λ_pgs − λ_exact| / max |λ_exact|
};

// Solves `count` planted problems of one shape with PGS and the enumeration, checks both against
// the planted δ* and the PGS δ against the bound above, and returns the figures.
Agreement agree_on_random_problems(const LcpShape& shape, int count, std::uint64_t seed,
                                   bool unique_impulse, Mode mode, double tolerance = 1e-6) {
  RandomStream root(seed);
  Agreement a;
  const PgsSettings s = settings(20000, tolerance, mode);
  for (int n = 0; n < count; ++n) {
    RandomStream r = root.child("problem", static_cast<std::uint64_t>(n));
    const test::PlantedLcp planted = planted_lcp(r, shape);
    const ExactLcpSolution exact = solve_lcp_by_enumeration(planted.problem);
    EXPECT_TRUE(exact.solvable) << "problem " << n;
    if (!exact.solvable) continue;
    EXPECT_LE((exact.violation - planted.violation).cwiseAbs().maxCoeff(), 1e-12) << n;

    VecX lambda;
    const PgsResult res = solve_pgs(planted.problem, s, lambda);
    EXPECT_EQ(res.outcome, PgsOutcome::converged)
        << "problem " << n << ": " << to_string(res.outcome);
    const VecX delta = violations(planted.problem, lambda);
    EXPECT_LE(worst_residual(planted.problem, delta, lambda).residual, s.threshold_um()) << n;
    const double error = (delta - exact.violation).cwiseAbs().maxCoeff();
    EXPECT_LE(error,
              violation_error_bound(planted.problem, lambda, exact.impulse, s.threshold_um()))
        << n;
    a.worst_delta_error = std::max(a.worst_delta_error, error);
    if (unique_impulse) {
      a.worst_lambda_error =
          std::max(a.worst_lambda_error, (lambda - exact.impulse).cwiseAbs().maxCoeff() /
                                             exact.impulse.cwiseAbs().maxCoeff());
    }
    a.max_iterations = std::max(a.max_iterations, res.iterations);
    a.iterations_sum += res.iterations;
  }
  std::printf(
      "    %s, tolerance %.0e: sweeps mean %.1f max %d; max |δ − δ_exact| %.2e µm = %.1f τ;"
      " max λ error %.2e\n",
      name(mode), tolerance, a.iterations_sum / count, a.max_iterations, a.worst_delta_error,
      a.worst_delta_error / s.threshold_um(), a.worst_lambda_error);
  return a;
}

// τ = 1e-6 × 0.01 µm, the paper's setting.
constexpr double kThreshold = 1e-8;

TEST(Pgs, RandomContactProblemsAgreeWithEnumeration) {
  LcpShape shape;
  shape.contacts = 8;
  for (Mode mode : {Mode::with_subspace_steps, Mode::plain}) {
    const Agreement a = agree_on_random_problems(shape, 40, 11, true, mode);
    // Nonsingular W: δ within a few τ (the factor is W's conditioning; these stay below 10).
    EXPECT_LE(a.worst_delta_error, 10 * kThreshold);
    EXPECT_LE(a.worst_lambda_error, 1e-4);
  }
}

TEST(Pgs, RedundantContactRowsAgreeInViolation) {
  LcpShape shape;
  shape.contacts = 8;
  shape.rank = 4;  // W of rank 4 on 8 rows: λ is not unique, δ is
  shape.pressed_fraction = 0.7;
  // At the paper's tolerance δ is within the bound above (and tens of τ in practice with plain
  // PGS); with the tolerance 100 times tighter, δ is within the paper's τ of the exact one.
  for (Mode mode : {Mode::with_subspace_steps, Mode::plain}) {
    agree_on_random_problems(shape, 40, 12, false, mode);
    const Agreement tight = agree_on_random_problems(shape, 40, 12, false, mode, 1e-8);
    EXPECT_LE(tight.worst_delta_error, kThreshold);
  }
}

TEST(Pgs, MixedProblemsWithEqualityBlocksAgreeWithEnumeration) {
  LcpShape shape;
  shape.contacts = 6;
  shape.equality_blocks = {3, 6, 1, 1};
  for (Mode mode : {Mode::with_subspace_steps, Mode::plain}) {
    const Agreement a = agree_on_random_problems(shape, 40, 13, true, mode);
    EXPECT_LE(a.worst_delta_error, 10 * kThreshold);
    EXPECT_LE(a.worst_lambda_error, 1e-4);
  }
}

TEST(Pgs, PureEqualitySystemMatchesTheLinearSolve) {
  RandomStream r(14);
  LcpShape shape;
  shape.contacts = 0;
  shape.equality_blocks = {3, 6, 1, 1, 1};
  const test::PlantedLcp planted = planted_lcp(r, shape);
  const MatX w = MatX(planted.problem.compliance);
  const VecX exact = w.ldlt().solve(-planted.problem.free_violation);
  EXPECT_LE((exact - planted.impulse).cwiseAbs().maxCoeff(), 1e-9 * planted.impulse.norm());

  for (Mode mode : {Mode::with_subspace_steps, Mode::plain}) {
    VecX lambda;
    const PgsResult res = solve_pgs(planted.problem, settings(20000, 1e-6, mode), lambda);
    ASSERT_EQ(res.outcome, PgsOutcome::converged);
    EXPECT_LE(violations(planted.problem, lambda).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LE((lambda - exact).cwiseAbs().maxCoeff(), 1e-4 * exact.cwiseAbs().maxCoeff());
    std::printf("    %s, 13 equality rows in blocks 3+6+1+1+1: %d sweeps\n", name(mode),
                res.iterations);
  }

  // All rows in one block: the block solve is the exact solve, one sweep.
  test::PlantedLcp one = planted;
  std::fill(one.problem.blocks.begin(), one.problem.blocks.end(), 0);
  VecX lambda_one;
  const PgsResult res_one = solve_pgs(one.problem, settings(), lambda_one);
  ASSERT_EQ(res_one.outcome, PgsOutcome::converged);
  EXPECT_EQ(res_one.iterations, 1);
  EXPECT_LE((lambda_one - exact).cwiseAbs().maxCoeff(), 1e-9 * exact.cwiseAbs().maxCoeff());
}

TEST(Pgs, WarmStartReducesSweepsOnARepeatedProblem) {
  for (Mode mode : {Mode::with_subspace_steps, Mode::plain}) {
    const PgsSettings s = settings(20000, 1e-6, mode);
    RandomStream r(15);
    LcpShape shape;
    shape.contacts = 8;
    shape.equality_blocks = {3};
    test::PlantedLcp planted = planted_lcp(r, shape);
    VecX cold;
    const PgsResult first = solve_pgs(planted.problem, s, cold);
    ASSERT_EQ(first.outcome, PgsOutcome::converged);

    // The same problem again: already solved at the start.
    VecX warm = cold;
    const PgsResult again = solve_pgs(planted.problem, s, warm);
    EXPECT_EQ(again.outcome, PgsOutcome::converged);
    EXPECT_EQ(again.iterations, 0);

    // The next step's problem: δ_free moved by 1 % of its size.
    for (Eigen::Index i = 0; i < planted.problem.size(); ++i) {
      planted.problem.free_violation[i] *= 1 + 0.01 * r.uniform(-1, 1);
    }
    VecX from_zero, from_last = cold;
    const PgsResult cold_next = solve_pgs(planted.problem, s, from_zero);
    const PgsResult warm_next = solve_pgs(planted.problem, s, from_last);
    ASSERT_EQ(cold_next.outcome, PgsOutcome::converged);
    ASSERT_EQ(warm_next.outcome, PgsOutcome::converged);
    EXPECT_LT(warm_next.iterations, cold_next.iterations);
    EXPECT_LE((violations(planted.problem, from_zero) - violations(planted.problem, from_last))
                  .cwiseAbs()
                  .maxCoeff(),
              10 * kThreshold);
    std::printf("    %s: cold %d sweeps, repeated 0, perturbed by 1 %%: cold %d, warm %d\n",
                name(mode), first.iterations, cold_next.iterations, warm_next.iterations);
  }
}

// Rows of very different compliance: W' = D W D with D² spanning 1e6, q' = D q, and residual
// scales 1/D so that every row's residual is the same length as before. Gauss–Seidel is
// invariant under that scaling: the sweeps and the (unscaled) solution must not change.
TEST(Pgs, DiagonalSpanningOneMillionSolvesLikeTheUnscaledProblem) {
  RandomStream r(16);
  LcpShape shape;
  shape.contacts = 8;
  shape.equality_blocks = {3, 1};
  const test::PlantedLcp planted = planted_lcp(r, shape);
  const Eigen::Index m = planted.problem.size();
  VecX d(m);
  for (Eigen::Index i = 0; i < m; ++i)
    d[i] = std::pow(10.0, -1.5 + 3.0 * double(i) / double(m - 1));
  LcpProblem scaled = planted.problem;
  scaled.compliance =
      (d.asDiagonal() * MatX(planted.problem.compliance) * d.asDiagonal()).sparseView(1.0, 0.0);
  scaled.free_violation = d.asDiagonal() * planted.problem.free_violation;
  scaled.residual_scale = d.cwiseInverse();
  const VecX diag = scaled.compliance.diagonal();
  EXPECT_GE(diag.maxCoeff() / diag.minCoeff(), 1e5);

  for (Mode mode : {Mode::with_subspace_steps, Mode::plain}) {
    const PgsSettings s = settings(20000, 1e-6, mode);
    VecX lambda, lambda_scaled;
    const PgsResult plain = solve_pgs(planted.problem, s, lambda);
    const PgsResult res = solve_pgs(scaled, s, lambda_scaled);
    ASSERT_EQ(plain.outcome, PgsOutcome::converged);
    ASSERT_EQ(res.outcome, PgsOutcome::converged);
    EXPECT_LE(std::abs(res.iterations - plain.iterations), 1);
    const VecX delta = d.cwiseInverse().asDiagonal() * violations(scaled, lambda_scaled);
    EXPECT_LE((delta - planted.violation).cwiseAbs().maxCoeff(), 10 * kThreshold);
    const ExactLcpSolution exact = solve_lcp_by_enumeration(scaled);
    ASSERT_TRUE(exact.solvable);
    EXPECT_LE(((exact.violation - violations(scaled, lambda_scaled)).array() *
               scaled.residual_scale.array())
                  .abs()
                  .maxCoeff(),
              10 * kThreshold);
    std::printf("    %s, diagonal span %.1e: %d sweeps (unscaled %d)\n", name(mode),
                diag.maxCoeff() / diag.minCoeff(), res.iterations, plain.iterations);
  }
}

TEST(Pgs, NonConvergenceIsReportedNotHidden) {
  RandomStream r(17);
  LcpShape shape;
  shape.contacts = 8;
  const test::PlantedLcp planted = planted_lcp(r, shape);
  VecX lambda;
  const PgsResult res = solve_pgs(planted.problem, settings(2), lambda);
  EXPECT_EQ(res.outcome, PgsOutcome::max_iterations);
  EXPECT_FALSE(res.converged());
  EXPECT_EQ(res.iterations, 2);
  EXPECT_GT(res.residual_um, settings().threshold_um());
  EXPECT_GE(res.worst_row, 0);
  EXPECT_LT(res.residual_um, res.initial_residual_um);
}

// The limit bounds the work of a step, subspace steps included: every conjugate-gradient
// iteration is charged like a sweep (a stalled step once ran for minutes in CG with 1000
// sweeps allowed). Rank-deficient with many pressed rows, so the subspace solves are long.
TEST(Pgs, SweepLimitAlsoBoundsTheSubspaceIterations) {
  RandomStream r(19);
  LcpShape shape;
  shape.contacts = 120;
  shape.equality_blocks = {6, 6, 3};
  shape.pressed_fraction = 0.8;
  shape.rank = 60;
  const test::PlantedLcp planted = planted_lcp(r, shape);
  for (int limit : {10, 20, 400}) {
    VecX lambda;
    const PgsResult res = solve_pgs(planted.problem, settings(limit), lambda);
    EXPECT_LE(res.iterations + res.subspace_iterations, limit) << limit;
    EXPECT_GE(res.iterations, 1);
    // Too few for this problem but enough for a subspace step, whose CG the limit cuts short.
    if (limit == 10) {
      EXPECT_EQ(res.outcome, PgsOutcome::max_iterations);
      EXPECT_GT(res.subspace_iterations, 0);
    }
    if (limit == 400) {
      EXPECT_EQ(res.outcome, PgsOutcome::converged);
    }
    std::printf("    limit %d: %s after %d sweeps + %d CG iterations\n", limit,
                to_string(res.outcome), res.iterations, res.subspace_iterations);
  }
}

TEST(Pgs, NotANumberIsReportedWithItsRow) {
  RandomStream r(18);
  LcpShape shape;
  shape.contacts = 5;
  const test::PlantedLcp planted = planted_lcp(r, shape);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    LcpProblem p = planted.problem;
    p.free_violation[3] = nan;
    VecX lambda;
    const PgsResult res = solve_pgs(p, settings(), lambda);
    EXPECT_EQ(res.outcome, PgsOutcome::not_finite);
    EXPECT_EQ(res.involved_rows, std::vector<Eigen::Index>{3});
  }
  {
    LcpProblem p = planted.problem;
    p.compliance.coeffRef(1, 2) = nan;
    VecX lambda;
    const PgsResult res = solve_pgs(p, settings(), lambda);
    EXPECT_EQ(res.outcome, PgsOutcome::not_finite);
    EXPECT_EQ(res.involved_rows, (std::vector<Eigen::Index>{1, 2}));
  }
  {
    VecX lambda = VecX::Zero(planted.problem.size());
    lambda[4] = std::numeric_limits<double>::infinity();
    const PgsResult res = solve_pgs(planted.problem, settings(), lambda);
    EXPECT_EQ(res.outcome, PgsOutcome::not_finite);
    EXPECT_EQ(res.involved_rows, std::vector<Eigen::Index>{4});
  }
}

TEST(Pgs, EmptyProblemIsSolved) {
  LcpProblem p = test::dense_lcp(MatX(0, 0), VecX(0), {});
  VecX lambda;
  const PgsResult res = solve_pgs(p, settings(), lambda);
  EXPECT_EQ(res.outcome, PgsOutcome::converged);
  EXPECT_EQ(res.iterations, 0);
}

TEST(Pgs, ContactProjectionKeepsImpulsesNonNegative) {
  // One open contact, one pressed: λ of the open one stays 0 even from a negative start.
  const MatX w = (MatX(2, 2) << 2e-3, 1e-3, 1e-3, 2e-3).finished();
  const VecX q = (VecX(2) << 0.03, -0.02).finished();
  LcpProblem p = test::dense_lcp(w, q, {ConstraintKind::contact, ConstraintKind::contact});
  VecX lambda = (VecX(2) << -5, 0).finished();
  const PgsResult res = solve_pgs(p, settings(), lambda);
  ASSERT_EQ(res.outcome, PgsOutcome::converged);
  EXPECT_EQ(lambda[0], 0);
  EXPECT_NEAR(lambda[1], 0.02 / 2e-3, 1e-6);  // δ_1 = −0.02 + 2e-3 λ_1 = 0
  EXPECT_NEAR(violations(p, lambda)[0], 0.03 + 1e-3 * 10, 1e-9);
}

}  // namespace
}  // namespace filosim
