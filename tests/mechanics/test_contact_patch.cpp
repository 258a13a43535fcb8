// A body–body contact patch at the level of the constraint layer: two elastic blocks (spring
// lattices of 6×6×6 nodes, 0.5 µm apart, E ≈ 10 kPa, each held by a kinematic core that is
// eliminated from its DoFs as docs/architecture.md's drivers do), pressed face to face with a
// curved indentation profile, one contact row per facing node pair. Nearby rows couple strongly
// through each block's elasticity (W is a smooth kernel), the classic slow case for Gauss–Seidel.
// The checks are on the blocks' own positions after the correction; the figures are sweeps and
// times for both modes.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>

#include "common/stopwatch.h"
#include "linear_test_component.h"
#include "mechanics/compliance.h"
#include "mechanics/lcp_problem.h"
#include "mechanics/pgs.h"

namespace filosim {
namespace {

using test::LinearTestComponent;

constexpr int kSide = 6;          // nodes per edge
constexpr double kSpacing = 0.5;  // µm
constexpr double kStep = 0.01;    // s

int node_index(int i, int j, int k) { return (i * kSide + j) * kSide + k; }

// Springs along edges, face and body diagonals of every lattice cube (k = E × spacing), the two
// central layers' middle 2×2×2 nodes kinematic (dropped), masses floored at 0.01 h² K_ii.
// `dof_of_node[n]` is the first DoF of node n, or -1 for a core node.
LinearTestComponent lattice_block(std::vector<int>& dof_of_node) {
  const int nodes = kSide * kSide * kSide;
  const double k_spring = 1e4 * kSpacing;  // pN/µm
  MatX k_full = MatX::Zero(3 * nodes, 3 * nodes);
  for (int i = 0; i < kSide; ++i) {
    for (int j = 0; j < kSide; ++j) {
      for (int k = 0; k < kSide; ++k) {
        for (int di = 0; di <= 1; ++di) {
          for (int dj = -1; dj <= 1; ++dj) {
            for (int dk = -1; dk <= 1; ++dk) {
              // each neighbour pair once: the first nonzero offset positive
              if (di == 0 && (dj < 0 || (dj == 0 && dk <= 0))) continue;
              const int i2 = i + di, j2 = j + dj, k2 = k + dk;
              if (i2 >= kSide || j2 < 0 || j2 >= kSide || k2 < 0 || k2 >= kSide) continue;
              const Vec3 e = Vec3(di, dj, dk).normalized();
              const Mat3 block = k_spring * e * e.transpose();
              const int a = 3 * node_index(i, j, k), b = 3 * node_index(i2, j2, k2);
              k_full.block<3, 3>(a, a) += block;
              k_full.block<3, 3>(b, b) += block;
              k_full.block<3, 3>(a, b) -= block;
              k_full.block<3, 3>(b, a) -= block;
            }
          }
        }
      }
    }
  }
  dof_of_node.assign(nodes, -1);
  std::vector<int> keep;
  for (int i = 0; i < kSide; ++i) {
    for (int j = 0; j < kSide; ++j) {
      for (int k = 0; k < kSide; ++k) {
        const bool core = (i == 2 || i == 3) && (j == 2 || j == 3) && (k == 2 || k == 3);
        if (core) continue;
        dof_of_node[node_index(i, j, k)] = static_cast<int>(keep.size());
        for (int d = 0; d < 3; ++d) keep.push_back(3 * node_index(i, j, k) + d);
      }
    }
  }
  const auto n = static_cast<Eigen::Index>(keep.size());
  MatX k_free(n, n);
  for (Eigen::Index r = 0; r < n; ++r) {
    for (Eigen::Index c = 0; c < n; ++c) k_free(r, c) = k_full(keep[r], keep[c]);
  }
  VecX mass(n);
  for (Eigen::Index r = 0; r < n; ++r) mass[r] = 0.01 * kStep * kStep * k_free(r, r);
  return LinearTestComponent(mass, k_free);
}

TEST(ContactPatch, TwoBlocksPressedFaceToFace) {
  std::vector<int> dof_a, dof_b;
  LinearTestComponent a = lattice_block(dof_a), b = lattice_block(dof_b);
  ASSERT_EQ(a.free_motion(), StepStatus::ok);
  ASSERT_EQ(b.free_motion(), StepStatus::ok);
  std::vector<Component*> components{&a, &b};

  // Block a's face i = 5 against block b's face i = 0: gap − contact distance, an indentation
  // of up to 0.05 µm in the middle, open by 0.02 µm at the corners.
  std::vector<ConstraintRow> rows;
  std::vector<std::array<int, 2>> dofs;
  const double centre = 0.5 * (kSide - 1) * kSpacing;
  for (int j = 0; j < kSide; ++j) {
    for (int k = 0; k < kSide; ++k) {
      const double y = j * kSpacing - centre, z = k * kSpacing - centre;
      ConstraintRow row;
      const int da = dof_a[node_index(kSide - 1, j, k)], db = dof_b[node_index(0, j, k)];
      row.entries = {{0, da, -1.0}, {1, db, 1.0}};  // δ grows as b moves +x, a moves −x
      row.free_violation = -0.05 + 0.07 * (y * y + z * z) / (2 * centre * centre);
      rows.push_back(row);
      dofs.push_back({da, db});
    }
  }
  Stopwatch build;
  const Compliance compliance(rows, components, kStep);
  const double build_ms = 1e3 * build.seconds();
  const LcpProblem problem = make_lcp_problem(rows, compliance.matrix());

  PgsSettings settings;
  settings.max_iterations = 20000;
  for (int interval : {5, 0}) {
    settings.subspace_interval = interval;
    VecX lambda;
    PgsResult res;
    Stopwatch solve;
    for (int repeat = 0; repeat < 10; ++repeat) {  // a time per solve well above the clock's
      lambda.resize(0);
      res = solve_pgs(problem, settings, lambda);
    }
    const double solve_ms = 1e3 * solve.seconds() / 10;
    ASSERT_EQ(res.outcome, PgsOutcome::converged) << to_string(res.outcome);
    int pressed = 0;
    for (Eigen::Index i = 0; i < lambda.size(); ++i) pressed += lambda[i] > 0;
    EXPECT_GE(pressed, 4);
    EXPECT_LT(pressed, static_cast<int>(rows.size()));  // the corners stay open
    std::printf(
        "    %s: %zu rows, %d pressed: %d sweeps + %d CG iterations, %.2f ms"
        " (compliance %.1f ms)\n",
        interval > 0 ? "PGS + subspace" : "plain PGS", rows.size(), pressed, res.iterations,
        res.subspace_iterations, solve_ms, build_ms);
    if (interval == 0) continue;
    const VecX xa = a.displacement(), xb = b.displacement();
    compliance.apply_correction(lambda, components);
    for (std::size_t i = 0; i < rows.size(); ++i) {  // the rows on the blocks' own motion
      const double after = rows[i].free_violation - (a.displacement() - xa)[dofs[i][0]] +
                           (b.displacement() - xb)[dofs[i][1]];
      EXPECT_GE(after, -settings.threshold_um()) << i;
      if (lambda[i] > 0) {
        EXPECT_LE(after, settings.threshold_um()) << i;
      }
    }
  }
}

}  // namespace
}  // namespace filosim
