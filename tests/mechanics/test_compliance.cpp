// The compliance W = h Σ_c H_c A_c⁻¹ H_cᵀ against a dense h H A⁻¹ Hᵀ over all components at
// once, its block sparsity, its independence of the thread count, and the correction against
// the components' own motion.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cstring>
#include <limits>
#include <memory>
#include <set>

#include "common/error.h"
#include "linear_test_component.h"
#include "mechanics/compliance.h"
#include "mechanics/lcp_problem.h"
#include "mechanics/pgs.h"
#include "support/finite_difference.h"

namespace filosim {
namespace {

using test::LinearTestComponent;

constexpr double kStep = 0.01;  // h [s]

struct Scene {
  std::vector<std::unique_ptr<LinearTestComponent>> owned;
  std::vector<Component*> components;
  std::vector<ConstraintRow> rows;
};

// `sizes.size()` random components; `row_count` random rows over the first `touched` of them,
// each on one or two components with 1–3 entries per component, plus a row with a repeated
// (component, DoF) pair and a row twice on one component (self contact).
Scene random_scene(std::uint64_t seed, const std::vector<Eigen::Index>& sizes, int touched,
                   int row_count) {
  RandomStream r(seed);
  Scene s;
  for (std::size_t c = 0; c < sizes.size(); ++c) {
    RandomStream rc = r.child("component", c);
    s.owned.push_back(
        std::make_unique<LinearTestComponent>(test::random_component(rc, sizes[c], 100.0)));
    s.components.push_back(s.owned.back().get());
  }
  RandomStream rr = r.child("rows");
  auto entry = [&](int c) {
    return ConstraintEntry{c, rr.uniform_int(0, sizes[c] - 1), rr.normal()};
  };
  for (int i = 0; i < row_count; ++i) {
    ConstraintRow row;
    row.kind = rr.uniform() < 0.5 ? ConstraintKind::contact : ConstraintKind::equality;
    const int a = static_cast<int>(rr.uniform_int(0, touched - 1));
    const int b = static_cast<int>(rr.uniform_int(0, touched - 1));
    for (int c : {a, b}) {
      if (c == b && b == a && rr.uniform() < 0.5) continue;
      for (int k = 0, n = static_cast<int>(rr.uniform_int(1, 3)); k < n; ++k) {
        row.entries.push_back(entry(c));
      }
    }
    row.free_violation = rr.uniform(-0.05, 0.05);
    s.rows.push_back(row);
  }
  ConstraintRow repeated;
  repeated.entries = {{0, 1, 0.5}, {0, 1, 0.25}, {1, 2, -1.0}};
  s.rows.push_back(repeated);
  ConstraintRow self;
  self.entries = {{1, 0, 1.0}, {1, 3, -1.0}};
  s.rows.push_back(self);
  return s;
}

// h H A⁻¹ Hᵀ with every component's DoFs side by side and A block diagonal.
MatX dense_compliance(const Scene& s) {
  std::vector<Eigen::Index> offset{0};
  for (const auto& c : s.owned) offset.push_back(offset.back() + c->dof_count());
  const Eigen::Index n = offset.back();
  const auto m = static_cast<Eigen::Index>(s.rows.size());
  MatX h_dense = MatX::Zero(m, n), a = MatX::Zero(n, n);
  for (std::size_t c = 0; c < s.owned.size(); ++c) {
    const Eigen::Index nc = s.owned[c]->dof_count();
    a.block(offset[c], offset[c], nc, nc) = s.owned[c]->system_matrix();
  }
  for (Eigen::Index i = 0; i < m; ++i) {
    for (const ConstraintEntry& e : s.rows[i].entries) {
      h_dense(i, offset[e.component] + e.dof) += e.coefficient;
    }
  }
  return kStep * h_dense * a.inverse() * h_dense.transpose();
}

void free_motion_all(Scene& s, std::uint64_t seed) {
  RandomStream r(seed);
  for (auto& c : s.owned) {
    VecX f(c->dof_count());
    for (Eigen::Index i = 0; i < f.size(); ++i) f[i] = r.normal(0, 10);
    c->set_external_force(f);
    ASSERT_EQ(c->free_motion(), StepStatus::ok);
  }
}

TEST(Compliance, EqualsTheDenseSchurComplement) {
  Scene s = random_scene(21, {5, 7, 4, 6}, 3, 10);
  free_motion_all(s, 22);
  const Compliance compliance(s.rows, s.components, kStep);
  EXPECT_TRUE(test::matrices_near(MatX(compliance.matrix()), dense_compliance(s), 1e-12));
  EXPECT_EQ(compliance.touched_components(), (std::vector<int>{0, 1, 2}));
  // One multi-column solve per touched component, none for the untouched one.
  EXPECT_EQ(s.owned[0]->solve_calls(), 1);
  EXPECT_EQ(s.owned[3]->solve_calls(), 0);
  EXPECT_TRUE(compliance.rows_of(3).empty());
}

TEST(Compliance, CouplesOnlyRowsThatShareAComponent) {
  Scene s = random_scene(23, {5, 7, 4, 6, 3}, 5, 14);
  free_motion_all(s, 24);
  const Compliance compliance(s.rows, s.components, kStep);
  const auto m = static_cast<Eigen::Index>(s.rows.size());
  std::vector<std::set<int>> touches(static_cast<std::size_t>(m));
  for (Eigen::Index i = 0; i < m; ++i) {
    for (const ConstraintEntry& e : s.rows[i].entries) touches[i].insert(e.component);
  }
  MatX stored = MatX::Zero(m, m);
  const SparseMatrix& w = compliance.matrix();
  for (Eigen::Index j = 0; j < w.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(w, j); it; ++it) stored(it.row(), j) = 1;
  }
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j < m; ++j) {
      bool share = false;
      for (int c : touches[i]) share = share || touches[j].count(c) > 0;
      EXPECT_EQ(stored(i, j) != 0, share) << i << ", " << j;
    }
  }
}

TEST(Compliance, SameBitsForOneAndTwoThreads) {
  const std::vector<Eigen::Index> sizes(8, 60);
  auto build = [&](int threads) {
    Scene s = random_scene(25, sizes, 8, 60);
    free_motion_all(s, 26);
    tbb::task_arena arena(threads);
    SparseMatrix w;
    VecX dv;
    arena.execute([&] {
      const Compliance c(s.rows, s.components, kStep);
      w = c.matrix();
      const VecX before = s.owned[3]->velocity();
      c.apply_correction(VecX::Ones(c.row_count()), s.components);
      dv = s.owned[3]->velocity() - before;
    });
    return std::make_pair(w, dv);
  };
  const auto [w1, dv1] = build(1);
  const auto [w2, dv2] = build(2);
  ASSERT_EQ(w1.nonZeros(), w2.nonZeros());
  EXPECT_EQ(std::memcmp(w1.valuePtr(), w2.valuePtr(), sizeof(double) * w1.nonZeros()), 0);
  EXPECT_EQ(std::memcmp(w1.innerIndexPtr(), w2.innerIndexPtr(), sizeof(int) * w1.nonZeros()), 0);
  EXPECT_EQ(dv1, dv2);
}

TEST(Compliance, CorrectionSatisfiesTheRowsOnTheComponentsOwnMotion) {
  Scene s = random_scene(27, {6, 9, 5}, 3, 0);
  // A root-like block of 3 equality rows tying DoFs 0–2 of component 0 to 0–2 of component 1,
  // and contacts between the components, some violated at the free state.
  s.rows.clear();
  RandomStream r(28);
  for (int k = 0; k < 3; ++k) {
    ConstraintRow row;
    row.kind = ConstraintKind::equality;
    row.block = 0;
    row.entries = {{0, k, 1.0}, {1, k, -1.0}};
    s.rows.push_back(row);
  }
  for (int k = 0; k < 6; ++k) {
    ConstraintRow row;
    row.entries = {{1, 3 + k % 6, r.uniform(0.2, 1.0)}, {2, k % 5, -r.uniform(0.2, 1.0)}};
    s.rows.push_back(row);
  }
  // Each row is g_i(x) = g0_i + Σ coefficient × x[dof]: δ_free = g(x_free), δ after = g(x).
  std::vector<double> offset;
  for (std::size_t i = 0; i < s.rows.size(); ++i) offset.push_back(r.uniform(-0.05, 0.03));
  auto row_values = [&]() {
    VecX g(static_cast<Eigen::Index>(s.rows.size()));
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      g[i] = offset[i];
      for (const ConstraintEntry& e : s.rows[i].entries) {
        g[i] += e.coefficient * s.owned[e.component]->displacement()[e.dof];
      }
    }
    return g;
  };
  free_motion_all(s, 29);
  const VecX free = row_values();
  for (std::size_t i = 0; i < s.rows.size(); ++i) s.rows[i].free_violation = free[i];
  std::vector<VecX> free_velocity;
  for (const auto& c : s.owned) free_velocity.push_back(c->velocity());

  const Compliance compliance(s.rows, s.components, kStep);
  const LcpProblem problem = make_lcp_problem(s.rows, compliance.matrix());
  VecX lambda;
  const PgsSettings settings;
  const PgsResult res = solve_pgs(problem, settings, lambda);
  ASSERT_EQ(res.outcome, PgsOutcome::converged);
  std::printf("    3 root rows + 6 contacts: %d sweeps, residual %.2e µm\n", res.iterations,
              res.residual_um);
  int pressed = 0, open = 0;
  for (std::size_t i = 3; i < s.rows.size(); ++i) (lambda[i] > 0 ? pressed : open) += 1;
  EXPECT_GE(pressed, 1);  // the case exercises both sides of Signorini
  EXPECT_GE(open, 1);
  compliance.apply_correction(lambda, s.components);

  VecX bad = lambda;
  bad[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(compliance.apply_correction(bad, s.components), NumericalError);
  const VecX after = row_values();
  EXPECT_TRUE(test::matrices_near(after, violations(problem, lambda), 1e-12));
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    if (s.rows[i].kind == ConstraintKind::equality) {
      EXPECT_LE(std::abs(after[i]), settings.threshold_um()) << i;
    } else {
      EXPECT_GE(after[i], -settings.threshold_um()) << i;
    }
  }
  for (int c = 0; c < 3; ++c) {  // Δv_c = A_c⁻¹ H_cᵀ λ_c
    const VecX g = compliance.generalized_impulse(c, lambda);
    EXPECT_TRUE(test::matrices_near(
        s.owned[c]->system_matrix() * (s.owned[c]->velocity() - free_velocity[c]), g, 1e-10));
  }
}

TEST(Compliance, MalformedRowsAreRefused) {
  Scene s = random_scene(30, {4, 4}, 2, 0);
  free_motion_all(s, 31);
  auto refuses = [&](ConstraintKind kind, ConstraintEntry entry, int block, double scale) {
    std::vector<ConstraintRow> rows(1);
    rows[0].kind = kind;
    rows[0].entries = {entry};
    rows[0].block = block;
    rows[0].residual_scale = scale;
    EXPECT_THROW(Compliance(rows, s.components, kStep), std::invalid_argument);
  };
  refuses(ConstraintKind::contact, {2, 0, 1.0}, -1, 1);  // no component 2
  refuses(ConstraintKind::contact, {1, 4, 1.0}, -1, 1);  // no DoF 4
  refuses(ConstraintKind::contact, {1, 0, 1.0}, 0, 1);   // block on a contact
  refuses(ConstraintKind::equality, {1, 0, 1.0}, 0, 0);  // residual scale 0
}

}  // namespace
}  // namespace filosim
