// Contact rows left out of a step's problem and checked at its correction (sim/deferred_rows.h):
// the reordering and the check on their own, then whole runs whose results must not depend on
// how many rows were left out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "../mechanics/linear_test_component.h"
#include "sim/deferred_rows.h"
#include "sim_fixtures.h"

namespace filosim {
namespace {

ConstraintRow row_with(ConstraintKind kind, double free_violation, std::uint32_t id) {
  ConstraintRow row;
  row.kind = kind;
  row.free_violation = free_violation;
  row.key.row = id;
  return row;
}

std::vector<std::uint32_t> ids(const std::vector<ConstraintRow>& rows) {
  std::vector<std::uint32_t> out;
  for (const ConstraintRow& r : rows) out.push_back(r.key.row);
  return out;
}

TEST(DeferredRows, FarRowsGoLastInOrderWithTheirStartingImpulses) {
  std::vector<ConstraintRow> rows = {
      row_with(ConstraintKind::equality, 5.0, 0),  // before first_contact: stays whatever q is
      row_with(ConstraintKind::contact, 0.2, 1),   // far
      row_with(ConstraintKind::contact, 0.01, 2),  // near
      row_with(ConstraintKind::contact, 0.3, 3),   // far but pressed last step
      row_with(ConstraintKind::contact, 0.05, 4),  // at the margin: in
      row_with(ConstraintKind::contact, 0.07, 5),  // far
  };
  VecX start(6);
  start << 1.0, 0.0, 0.0, 2.0, 0.0, 0.0;
  const Eigen::Index in = defer_far_rows(rows, start, 1, 0.05);
  EXPECT_EQ(in, 4);
  EXPECT_EQ(ids(rows), (std::vector<std::uint32_t>{0, 2, 3, 4, 1, 5}));
  VecX expected(6);
  expected << 1.0, 0.0, 2.0, 0.0, 0.0, 0.0;
  EXPECT_EQ(start, expected);
}

TEST(DeferredRows, NothingMovesWhenNoRowIsFar) {
  std::vector<ConstraintRow> rows = {row_with(ConstraintKind::contact, 0.01, 7),
                                     row_with(ConstraintKind::contact, -0.02, 8)};
  VecX start = VecX::Zero(2);
  EXPECT_EQ(defer_far_rows(rows, start, 0, 0.05), 2);
  EXPECT_EQ(ids(rows), (std::vector<std::uint32_t>{7, 8}));
}

TEST(DeferredRows, ViolationAtTheCorrectionIsTheRowsOwnDefinition) {
  ConstraintRow row = row_with(ConstraintKind::contact, 0.1, 0);
  row.entries = {{0, 1, 2.0}, {2, 0, -1.5}, {1, 2, 4.0}};  // component 1 untouched: Δv empty
  std::vector<VecX> dv(3);
  dv[0] = VecX::Zero(3);
  dv[0][1] = 0.25;
  dv[2] = VecX::Constant(1, -2.0);
  const double h = 0.01;
  EXPECT_DOUBLE_EQ(deferred_violation(row, dv, h), 0.1 + h * (2.0 * 0.25 + -1.5 * -2.0));
}

TEST(DeferredRows, RowsTheCorrectionBroughtNearJoinTheProblem) {
  std::vector<ConstraintRow> rows = {
      row_with(ConstraintKind::contact, 0.0, 0), row_with(ConstraintKind::contact, 0.2, 1),
      row_with(ConstraintKind::contact, 0.2, 2), row_with(ConstraintKind::contact, 0.2, 3)};
  VecX start(4), violation(4);
  start << 3.0, 0.0, 0.0, 0.0;
  violation << 0.0, 0.2, -0.01, 0.04;  // rows 2 (violated) and 3 (within the margin) come in
  const Eigen::Index in = admit_deferred_rows(rows, start, violation, 1, 0.05);
  EXPECT_EQ(in, 3);
  EXPECT_EQ(ids(rows), (std::vector<std::uint32_t>{0, 2, 3, 1}));
  VecX expected_violation(4);
  expected_violation << 0.0, -0.01, 0.04, 0.2;
  EXPECT_EQ(violation, expected_violation);
  EXPECT_EQ(start[0], 3.0);
}

// Two free particles on a line (one DoF each, unit mass, no stiffness). Row 0 presses particle 0
// 0.1 µm forwards; row 1 is a contact 0.08 µm ahead of it with particle 1, far at the free
// state, so it starts deferred; row 2 is particle 1 against a wall 0.5 µm behind it. Solving
// row 0 alone pushes particle 0 through row 1 (δ = −0.02 µm): row 1 joins, the step is solved
// again, and particle 0 pushes particle 1 on by 0.02 µm. Row 2 stays out all along.
TEST(DeferredRows, ARowTheCorrectionViolatesJoinsAndTheStepIsSolvedAgain) {
  const double h = 0.01;
  const auto solve = [&](double margin, std::vector<double>& velocities) {
    std::vector<test::LinearTestComponent> particles;
    for (int i = 0; i < 2; ++i)
      particles.emplace_back(VecX::Ones(1), MatX::Zero(1, 1), 0.1, 0.1, h);
    std::vector<Component*> components;
    for (auto& p : particles) {
      EXPECT_EQ(p.free_motion(), StepStatus::ok);
      components.push_back(&p);
    }
    std::vector<ConstraintRow> rows = {row_with(ConstraintKind::contact, -0.1, 0),
                                       row_with(ConstraintKind::contact, 0.08, 1),
                                       row_with(ConstraintKind::contact, 0.5, 2)};
    rows[0].entries = {{0, 0, 1.0}};
    rows[1].entries = {{1, 0, 1.0}, {0, 0, -1.0}};
    rows[2].entries = {{1, 0, 1.0}};
    PgsSettings pgs;
    DeferredSolution s =
        solve_deferring_far_rows(rows, 0, VecX::Zero(3), components, h, pgs, margin);
    EXPECT_TRUE(s.result.converged());
    velocities = {particles[0].velocity()[0], particles[1].velocity()[0]};
    std::vector<double> by_key(3);
    for (std::size_t i = 0; i < rows.size(); ++i)
      by_key[rows[i].key.row] = s.violation[static_cast<Eigen::Index>(i)];
    EXPECT_NEAR(by_key[0], 0.0, 1e-8);
    EXPECT_NEAR(by_key[1], 0.0, 1e-8);
    EXPECT_NEAR(by_key[2], 0.52, 1e-8);
    return s;
  };
  std::vector<double> deferred_v, all_v;
  const DeferredSolution deferred = solve(0.05, deferred_v);
  const DeferredSolution all = solve(10.0, all_v);
  EXPECT_EQ(deferred.rounds, 2);
  EXPECT_EQ(deferred.deferred, 1);
  EXPECT_EQ(all.rounds, 1);
  EXPECT_EQ(all.deferred, 0);
  EXPECT_NEAR(deferred_v[0], 0.1 / h, 1e-6);
  EXPECT_NEAR(deferred_v[1], 0.02 / h, 1e-6);
  EXPECT_NEAR(deferred_v[0], all_v[0], 1e-6);
  EXPECT_NEAR(deferred_v[1], all_v[1], 1e-6);
}

struct RunSummary {
  std::vector<Mat3X> bodies;  // the final node positions
  long deferred = 0, resolved = 0;
  double max_penetration_um = 0;
  bool all_converged = true;
};

RunSummary run_with_margin(double margin_um) {
  Scene scene = test::validation_scene("two_spheres_contact.toml");
  scene.solver.defer_margin_um = margin_um;
  test::SceneRun run(scene);
  RunSummary out;
  for (long s = 0; s < total_steps(scene); ++s) {
    const StepRecord& r = run.sim().step();
    out.max_penetration_um = std::max(out.max_penetration_um, r.max_penetration_um);
    out.all_converged = out.all_converged && r.pgs_converged;
  }
  out.deferred = run.sim().totals().deferred_rows_total;
  out.resolved = run.sim().totals().steps_resolved;
  out.bodies = run.now().body_positions;
  return out;
}

double largest_distance(const RunSummary& a, const RunSummary& b) {
  double d = 0;
  for (std::size_t c = 0; c < a.bodies.size(); ++c) {
    d = std::max(d, (a.bodies[c] - b.bodies[c]).colwise().norm().maxCoeff());
  }
  return d;
}

// Two spheres pushed into each other (alarm_distance 0.05 µm): with a margin beyond the alarm
// distance no row is left out; with 5 nm the rows far from the patch are; with 0.1 nm every
// row not pressed in the last step or already within 0.1 nm is. The problem is the same, so
// are its solutions: the bodies end within a small multiple of the solver's tolerance
// (1e-8 µm) of each other.
TEST(DeferredRows, RunsAgreeWhateverTheMargin) {
  const RunSummary all = run_with_margin(1.0);
  const RunSummary some = run_with_margin(0.005);
  const RunSummary most = run_with_margin(1e-4);
  EXPECT_EQ(all.deferred, 0);
  EXPECT_EQ(all.resolved, 0);
  EXPECT_GT(some.deferred, 0);
  EXPECT_GT(most.deferred, some.deferred);
  for (const RunSummary* r : {&all, &some, &most}) {
    EXPECT_TRUE(r->all_converged);
    EXPECT_LT(r->max_penetration_um, 1e-6);
  }
  EXPECT_LT(largest_distance(all, some), 1e-6);
  EXPECT_LT(largest_distance(all, most), 1e-6);
  std::printf(
      "rows left out: %ld and %ld (steps solved again: %ld and %ld); largest node "
      "distance from the run without: %.3g and %.3g um\n",
      some.deferred, most.deferred, some.resolved, most.resolved, largest_distance(all, some),
      largest_distance(all, most));
}

}  // namespace
}  // namespace filosim
