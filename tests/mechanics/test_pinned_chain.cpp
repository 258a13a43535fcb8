// The hard case of docs/architecture.md's scale warning, at the level of the constraint layer: a
// filopodium-like chain pinned at its root (a free hinge: its rotation is held only by the mass
// floor), pushed by a tip force flat against a plane. Every contact row and the root rows couple
// through the chain's soft rigid modes. The figures are the PGS sweeps per step; the checks are
// on the chain's own positions after the correction.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <memory>
#include <numbers>

#include "linear_test_component.h"
#include "mechanics/compliance.h"
#include "mechanics/constraint_warm_start.h"
#include "mechanics/lcp_problem.h"
#include "mechanics/pgs.h"

namespace filosim {
namespace {

using test::LinearTestComponent;

// A chain of n nodes along x with spacing `length`: axial springs EA/L on x, and bending
// EI/L³ (y_{i−1} − 2 y_i + y_{i+1})² on y and on z, whose null space is the rigid translations
// and rotations. Radius 0.1 µm, E = 500 kPa (the paper's filopodium), water density; masses
// floored at ratio × h² × the node's largest stiffness diagonal.
LinearTestComponent pinned_chain(int n, double length, double h, double floor_ratio) {
  const double radius = 0.1, young = 5e5;
  const double area = std::numbers::pi * radius * radius;
  const double inertia = std::numbers::pi * std::pow(radius, 4) / 4;
  const double axial = young * area / length, bending = young * inertia / std::pow(length, 3);
  MatX k = MatX::Zero(3 * n, 3 * n);
  for (int i = 0; i + 1 < n; ++i) {  // axial, first differences of x
    const int a = 3 * i, b = 3 * (i + 1);
    k(a, a) += axial, k(b, b) += axial, k(a, b) -= axial, k(b, a) -= axial;
  }
  for (int axis : {1, 2}) {  // bending, second differences of y and of z
    for (int i = 1; i + 1 < n; ++i) {
      const int idx[3] = {3 * (i - 1) + axis, 3 * i + axis, 3 * (i + 1) + axis};
      const double c[3] = {1, -2, 1};
      for (int p = 0; p < 3; ++p) {
        for (int q = 0; q < 3; ++q) k(idx[p], idx[q]) += bending * c[p] * c[q];
      }
    }
  }
  const double physical = 1e-9 * area * length;  // mg: 1e-9 mg/µm³ (water)
  VecX mass(3 * n);
  for (int i = 0; i < n; ++i) {
    const double diag = k.diagonal().segment(3 * i, 3).maxCoeff();
    mass.segment(3 * i, 3).setConstant(std::max(physical, floor_ratio * h * h * diag));
  }
  return LinearTestComponent(mass, k, 0.1, 0.1, h);
}

void swing_against_plane(double floor_ratio, int subspace_interval = 5) {
  const int n = 11;
  const double h = 0.01, contact_distance = 0.01, plane_y = 0.05;
  LinearTestComponent chain = pinned_chain(n, 0.5, h, floor_ratio);
  std::vector<Component*> components{&chain};
  VecX force = VecX::Zero(3 * n);
  for (int i = 1; i < n; ++i) force[3 * i + 1] = 20;  // pN towards the plane, along the chain
  force[3 * (n - 1) + 1] = 100;                       // and at the tip
  chain.set_external_force(force);

  PgsSettings settings;
  settings.contact_distance_um = contact_distance;
  settings.subspace_interval = subspace_interval;
  ImpulseMemory memory;
  int sweeps_max = 0, sweeps_sum = 0, steps = 20, pressed_last = 0;
  for (int step = 0; step < steps; ++step) {
    ASSERT_EQ(chain.free_motion(), StepStatus::ok);
    const VecX x_free = chain.displacement();
    std::vector<ConstraintRow> rows;
    for (int d = 0; d < 3; ++d) {  // the pinned root: node 0 stays where the body holds it
      ConstraintRow row;
      row.kind = ConstraintKind::equality;
      row.block = 0;
      row.entries = {{0, d, 1.0}};
      row.free_violation = x_free[d];
      row.key = {0, 0, 0, 0, static_cast<std::uint32_t>(d)};
      rows.push_back(row);
    }
    for (int i = 1; i < n; ++i) {  // node i against the plane y = plane_y
      ConstraintRow row;
      row.entries = {{0, 3 * i + 1, -1.0}};
      row.free_violation = plane_y - x_free[3 * i + 1] - contact_distance;
      row.key = {0, static_cast<std::uint64_t>(i), 1, 0, 0};
      rows.push_back(row);
    }
    const Compliance compliance(rows, components, h);
    const LcpProblem problem = make_lcp_problem(rows, compliance.matrix());
    VecX lambda = memory.starting_impulse(rows);
    const PgsResult res = solve_pgs(problem, settings, lambda);
    ASSERT_EQ(res.outcome, PgsOutcome::converged)
        << "step " << step << ": " << to_string(res.outcome) << ", residual " << res.residual_um;
    memory.remember(rows, lambda);
    compliance.apply_correction(lambda, components);
    sweeps_max = std::max(sweeps_max, res.iterations);
    sweeps_sum += res.iterations;

    const VecX& x = chain.displacement();
    EXPECT_LE(x.head(3).cwiseAbs().maxCoeff(), settings.threshold_um()) << step;
    pressed_last = 0;
    for (int i = 1; i < n; ++i) {
      EXPECT_LE(x[3 * i + 1], plane_y - contact_distance + settings.threshold_um()) << step;
      pressed_last += lambda[2 + i] > 0;
    }
    if (step == 0) {  // how badly W is conditioned: the hinge mode against the bending ones
      const VecX eig = Eigen::SelfAdjointEigenSolver<MatX>(MatX(problem.compliance)).eigenvalues();
      std::printf("    W eigenvalues %.2e .. %.2e [µm/(pN·s)]\n", eig.minCoeff(), eig.maxCoeff());
    }
  }
  EXPECT_GE(pressed_last, 2);  // the chain lies against the plane, not just its tip
  std::printf(
      "    %s, mass floor %.0e: %d steps, sweeps mean %.1f max %d, %d of %d contacts pressed"
      " at the end\n",
      subspace_interval > 0 ? "PGS + subspace" : "plain PGS", floor_ratio, steps,
      double(sweeps_sum) / steps, sweeps_max, pressed_last, n - 1);
}

// The project's default floor (solver.min_mass_ratio = 0.01), and floors down to 1e-8, where
// the hinge mode's compliance is ~1e8 times the bending one's.
TEST(PinnedChain, SwingsAgainstAPlaneWithTheDefaultMassFloor) { swing_against_plane(0.01); }
TEST(PinnedChain, SwingsAgainstAPlaneWithTheDefaultMassFloorPlainPgs) {
  swing_against_plane(0.01, 0);
}
TEST(PinnedChain, SwingsAgainstAPlaneWithAMassFloorOf1e5) { swing_against_plane(1e-5); }
TEST(PinnedChain, SwingsAgainstAPlaneWithAMassFloorOf1e8) { swing_against_plane(1e-8); }

// Physical masses (no floor, ~1e-10 of h²K): the tip force flings the free chain 3e8 µm in its
// free motion, and no δ = q + Wλ of that size can be evaluated to τ = 1e-8 µm in double
// precision. The solver must say so (not converged, not infeasible), never claim success.
TEST(PinnedChain, WithPhysicalMassTheSolverReportsInsteadOfPretending) {
  const int n = 11;
  const double h = 0.01;
  LinearTestComponent chain = pinned_chain(n, 0.5, h, 0);
  std::vector<Component*> components{&chain};
  VecX force = VecX::Zero(3 * n);
  force[3 * (n - 1) + 1] = 100;
  chain.set_external_force(force);
  ASSERT_EQ(chain.free_motion(), StepStatus::ok);
  std::vector<ConstraintRow> rows;
  for (int d = 0; d < 3; ++d) {
    ConstraintRow row;
    row.kind = ConstraintKind::equality;
    row.block = 0;
    row.entries = {{0, d, 1.0}};
    row.free_violation = chain.displacement()[d];
    rows.push_back(row);
  }
  ConstraintRow tip;
  tip.entries = {{0, 3 * (n - 1) + 1, -1.0}};
  tip.free_violation = 0.05 - chain.displacement()[3 * (n - 1) + 1] - 0.01;
  rows.push_back(tip);
  const Compliance compliance(rows, components, h);
  const LcpProblem problem = make_lcp_problem(rows, compliance.matrix());
  EXPECT_LT(problem.free_violation[3], -1e6);
  const PgsSettings settings;
  VecX lambda;
  const PgsResult res = solve_pgs(problem, settings, lambda);
  EXPECT_EQ(res.outcome, PgsOutcome::max_iterations) << to_string(res.outcome);
  EXPECT_GT(res.roundoff_um, settings.threshold_um());
  EXPECT_EQ(res.roundoff_um, violation_roundoff_um(problem, lambda));
  std::printf("    physical mass: δ_free %.1e µm, outcome \"%s\", residual %.1e ± %.1e µm\n",
              problem.free_violation[3], to_string(res.outcome), res.residual_um, res.roundoff_um);
}

}  // namespace
}  // namespace filosim
