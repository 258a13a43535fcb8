// The warped compliance mode of a tet body (mechanics/tet_body.h, rest_compliance.h,
// preconditioned_cg.h): the rest compliance cache against dense algebra, warped against exact
// where they must agree (at rest, under a rigid rotation), the free motion against the exact
// mode's, and the correction consistent with the compliance it reports.
#include <gtest/gtest.h>

#include "common/random.h"
#include "common/state_archive.h"
#include "mechanics/preconditioned_cg.h"
#include "mechanics/rest_compliance.h"
#include "mechanics/tet_body.h"
#include "mechanics/tet_core.h"
#include "tet_test_materials.h"
#include "tet_test_meshes.h"

namespace filosim {
namespace {

using test::kPaperMassRatio;
using test::kPaperTimeStep;

TetBodySettings settings(ComplianceMode mode, std::vector<Eigen::Index> core,
                         double free_motion_tolerance = 1e-10) {
  TetBodySettings s{kPaperTimeStep, kPaperMassRatio, std::move(core)};
  s.compliance = mode;
  s.free_motion_tolerance = free_motion_tolerance;
  return s;
}

MatX dense_symmetric(const SparseUpper& upper) {
  const MatX u = MatX(upper);
  return u + u.transpose() - MatX(u.diagonal().asDiagonal());
}

// k random rows over `dofs` columns, each touching `nodes_per_row` random nodes (3 entries each).
SparseRowMatrix random_rows(Eigen::Index k, Eigen::Index dofs, int nodes_per_row,
                            RandomStream& random) {
  std::vector<Eigen::Triplet<double>> t;
  const Eigen::Index nodes = dofs / 3;
  for (Eigen::Index r = 0; r < k; ++r) {
    for (int j = 0; j < nodes_per_row; ++j) {
      const auto node = std::min<Eigen::Index>(
          nodes - 1, static_cast<Eigen::Index>(random.uniform(0, static_cast<double>(nodes))));
      for (int d = 0; d < 3; ++d) {
        t.emplace_back(static_cast<int>(r), static_cast<int>(3 * node + d), random.normal());
      }
    }
  }
  SparseRowMatrix h(k, dofs);
  h.setFromTriplets(t.begin(), t.end());
  return h;
}

// k rows over `dofs` columns in runs of `run` consecutive rows on the same `nodes_per_row`
// random nodes (as a root's three position or orientation rows), each with its own entries.
SparseRowMatrix rows_in_runs(Eigen::Index k, Eigen::Index dofs, int nodes_per_row, int run,
                             RandomStream& random) {
  std::vector<Eigen::Triplet<double>> t;
  const Eigen::Index nodes = dofs / 3;
  std::vector<Eigen::Index> chosen;
  for (Eigen::Index r = 0; r < k; ++r) {
    if (r % run == 0) {
      chosen.clear();
      for (int j = 0; j < nodes_per_row; ++j) {
        chosen.push_back(std::min<Eigen::Index>(
            nodes - 1, static_cast<Eigen::Index>(random.uniform(0, static_cast<double>(nodes)))));
      }
    }
    for (const Eigen::Index node : chosen) {
      for (int d = 0; d < 3; ++d) {
        t.emplace_back(static_cast<int>(r), static_cast<int>(3 * node + d), random.normal());
      }
    }
  }
  SparseRowMatrix h(k, dofs);
  h.setFromTriplets(t.begin(), t.end());
  return h;
}

double relative_difference(const MatX& a, const MatX& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

TEST(RestCompliance, QuadraticFormEqualsDenseAlgebraAsTheCacheGrows) {
  RandomStream random = RandomStream(8).child("rest_compliance");
  const TetMesh mesh = test::ball_mesh(3, 3.0);
  const TetBody body(mesh, test::paper_body_material(),
                     settings(ComplianceMode::warped, select_core_nodes(mesh, 1.0)));
  const SparseUpper& a0 = body.system_matrix();  // A₀: the warped constructor builds it
  const MatX inverse = dense_symmetric(a0).inverse();
  RestCompliance cache;
  cache.factorize(a0);
  // Three calls: the second touches some cached nodes and some new ones, the third only old.
  // Then rows that share their nodes in runs of 4 and 2 (made up to three at a time).
  const SparseRowMatrix first = random_rows(7, a0.rows(), 3, random);
  const SparseRowMatrix second = random_rows(11, a0.rows(), 20, random);
  const SparseRowMatrix fours = rows_in_runs(13, a0.rows(), 9, 4, random);
  const SparseRowMatrix pairs = rows_in_runs(6, a0.rows(), 4, 2, random);
  for (const SparseRowMatrix* rows : {&first, &second, &first, &fours, &pairs}) {
    const MatX expected = MatX(*rows) * inverse * MatX(*rows).transpose();
    const MatX w = cache.quadratic_form(*rows);
    EXPECT_LT(relative_difference(w, expected), 1e-10);
    EXPECT_EQ(w, w.transpose());  // exactly symmetric
  }
  const Eigen::Index cached = cache.cached_nodes();
  EXPECT_GT(cached, 0);
  cache.quadratic_form(fours);
  EXPECT_EQ(cache.cached_nodes(), cached);  // nothing new to cache
}

// A checkpoint holds the cache's nodes and how they were added, not its blocks
// (rest_compliance.h): a cache restored into a freshly factorised one gives the same bits as the
// one saved, for rows on old nodes and for rows that then add new ones.
TEST(RestCompliance, ARestoredCacheGivesTheSameBits) {
  RandomStream random = RandomStream(8).child("rest_compliance_restore");
  const TetMesh mesh = test::ball_mesh(3, 3.0);
  const TetBody body(mesh, test::paper_body_material(),
                     settings(ComplianceMode::warped, select_core_nodes(mesh, 1.0)));
  const SparseUpper& a0 = body.system_matrix();
  RestCompliance saved;
  saved.factorize(a0);
  const SparseRowMatrix first = random_rows(8, a0.rows(), 12, random);  // a batch of 64 and more
  const SparseRowMatrix second = random_rows(3, a0.rows(), 3, random);
  const SparseRowMatrix third = random_rows(3, a0.rows(), 6, random);
  saved.quadratic_form(first);
  EXPECT_GT(saved.cached_nodes(), 64);  // solved in two batches
  saved.quadratic_form(second);
  StateWriter out;
  out(saved);
  RestCompliance restored;
  restored.factorize(a0);
  StateReader in(out.bytes());
  in(restored);
  EXPECT_TRUE(in.at_end());
  const Eigen::Index cached = saved.cached_nodes();
  EXPECT_EQ(restored.cached_nodes(), cached);
  for (const SparseRowMatrix* rows : {&second, &first, &third}) {
    EXPECT_EQ(restored.quadratic_form(*rows), saved.quadratic_form(*rows));
  }
  EXPECT_GT(saved.cached_nodes(), cached);  // third added nodes, the same to both
  EXPECT_EQ(restored.cached_nodes(), saved.cached_nodes());
}

TEST(PreconditionedCg, SolvesAnSpdSystemToTheTolerance) {
  RandomStream random = RandomStream(8).child("pcg");
  const Eigen::Index n = 40;
  MatX b(n, n);
  for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = random.normal();
  const MatX a = b * b.transpose() + n * MatX::Identity(n, n);
  VecX rhs(n);
  for (Eigen::Index i = 0; i < n; ++i) rhs[i] = random.normal();
  const VecX diagonal = a.diagonal();
  VecX x;
  const PcgResult result = solve_pcg(
      [&](const VecX& v, VecX& out) { out = a * v; },
      [&](const VecX& r, VecX& out) { out = r.cwiseQuotient(diagonal); }, rhs, x, 1e-12, 200);
  ASSERT_TRUE(result.converged);
  EXPECT_LE(result.relative_residual, 1e-12);
  EXPECT_LT((x - a.ldlt().solve(rhs)).norm(), 1e-9 * x.norm());
  // Started from the solution it stops at once; from 0 an exact preconditioner converges in
  // one iteration; b = 0 gives x = 0 at once.
  const PcgResult again = solve_pcg(
      [&](const VecX& v, VecX& out) { out = a * v; },
      [&](const VecX& r, VecX& out) { out = r.cwiseQuotient(diagonal); }, rhs, x, 1e-8, 200);
  EXPECT_TRUE(again.converged);
  EXPECT_EQ(again.iterations, 0);
  const MatX inverse = a.inverse();
  x.resize(0);
  EXPECT_EQ(solve_pcg([&](const VecX& v, VecX& out) { out = a * v; },
                      [&](const VecX& r, VecX& out) { out = inverse * r; }, rhs, x, 1e-10, 5)
                .iterations,
            1);
  const PcgResult zero =
      solve_pcg([&](const VecX& v, VecX& out) { out = a * v; },
                [&](const VecX& r, VecX& out) { out = r; }, VecX::Zero(n), x, 1e-10, 5);
  EXPECT_TRUE(zero.converged);
  EXPECT_EQ(x, VecX::Zero(n));
}

// A body in both modes, stepped once from the same state.
struct BodyPair {
  TetBody exact, warped;
  BodyPair(const TetMesh& mesh, const std::vector<Eigen::Index>& core,
           double free_motion_tolerance = 1e-10)
      : exact(mesh, test::paper_body_material(), settings(ComplianceMode::exact, core)),
        warped(mesh, test::paper_body_material(),
               settings(ComplianceMode::warped, core, free_motion_tolerance)) {}
  void set(const Mat3X& x, const Mat3X& v, const Mat3X& core_targets) {
    for (TetBody* b : {&exact, &warped}) {
      b->set_positions(x);
      b->set_velocities(v);
      b->set_core_target_positions(core_targets);
    }
  }
  void step() {
    ASSERT_EQ(exact.free_motion(), StepStatus::ok);
    ASSERT_EQ(warped.free_motion(), StepStatus::ok);
  }
};

Mat3X core_positions(const TetBody& body, const Mat3X& x) {
  Mat3X c(3, static_cast<Eigen::Index>(body.core_nodes().size()));
  for (std::size_t k = 0; k < body.core_nodes().size(); ++k) {
    c.col(static_cast<Eigen::Index>(k)) = x.col(body.core_nodes()[k]);
  }
  return c;
}

TEST(TetWarped, CompliancesAgreeAtRestAndUnderARigidRotation) {
  RandomStream random = RandomStream(8).child("warped_rotation");
  const TetMesh mesh = test::ball_mesh(3, 3.0);
  BodyPair pair(mesh, select_core_nodes(mesh, 1.0));
  const SparseRowMatrix rows = random_rows(9, pair.exact.dof_count(), 4, random);
  for (const double angle : {0.0, 0.7, 3.0}) {
    const Mat3 q = Eigen::AngleAxisd(angle, Vec3(1, 2, -1).normalized()).toRotationMatrix();
    const Mat3X x = q * mesh.rest_positions;  // no strain: A = Q A₀ Qᵀ exactly
    pair.set(x, Mat3X::Zero(3, mesh.node_count()), core_positions(pair.exact, x));
    pair.step();
    EXPECT_LT(relative_difference(pair.warped.compliance(rows), pair.exact.compliance(rows)), 1e-9)
        << angle;
    EXPECT_LT((pair.warped.positions() - pair.exact.positions()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// A strained, moving state of a ball: twisted about z by up to ±0.3 rad (every element
// rotated differently), roughened, with random velocities.
struct StrainedState {
  Mat3X x, v;
  StrainedState(const TetMesh& mesh, RandomStream& random)
      : x(mesh.rest_positions), v(3, mesh.node_count()) {
    for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
      const Vec3 p = mesh.rest_positions.col(i);
      x.col(i) = Eigen::AngleAxisd(0.1 * p.z(), Vec3::UnitZ()) * p;
      for (int d = 0; d < 3; ++d) {
        x(d, i) += 0.02 * random.uniform(-1, 1);
        v(d, i) = random.normal();
      }
    }
  }
};

TEST(TetWarped, FreeMotionIsTheExactStepAndTheCorrectionMatchesItsCompliance) {
  RandomStream random = RandomStream(8).child("warped_free_motion");
  const TetMesh mesh = test::ball_mesh(3, 3.0);
  BodyPair pair(mesh, select_core_nodes(mesh, 1.0));
  const StrainedState start(mesh, random);
  const Mat3X& x = start.x;
  pair.set(x, start.v, core_positions(pair.exact, mesh.rest_positions));
  pair.step();
  const double motion = (pair.exact.positions() - x).cwiseAbs().maxCoeff();
  EXPECT_LT((pair.warped.positions() - pair.exact.positions()).cwiseAbs().maxCoeff(),
            1e-7 * motion);
  EXPECT_GT(pair.warped.last_free_motion_iterations(), 0);
  EXPECT_FALSE(pair.warped.last_free_motion_factorized());
  EXPECT_TRUE(pair.exact.last_free_motion_factorized());

  // The impulse moves the rows' values by exactly W λ / h (the layer scales W by h): the
  // constraints are met for the correction that is applied, not for a nearby one.
  const SparseRowMatrix rows = random_rows(6, pair.warped.dof_count(), 3, random);
  VecX lambda(rows.rows());
  for (Eigen::Index r = 0; r < lambda.size(); ++r) lambda[r] = random.normal();
  const MatX w = pair.warped.compliance(rows);
  const Mat3X before = pair.warped.velocities();
  pair.warped.apply_impulse(rows.transpose() * lambda);
  VecX dv(pair.warped.dof_count());
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
    const Eigen::Index d = pair.warped.dof_index(i);
    if (d >= 0) dv.segment<3>(d) = pair.warped.velocities().col(i) - before.col(i);
  }
  EXPECT_LT((rows * dv - w * lambda).cwiseAbs().maxCoeff(),
            1e-9 * (w * lambda).cwiseAbs().maxCoeff());
  // ... and that compliance is close to the exact one for this moderate strain.
  EXPECT_LT(relative_difference(w, pair.exact.compliance(rows)), 0.1);
}

// solver.free_motion_tolerance: the warped free motion's distance from the exact step shrinks
// with the tolerance, and stays within a small multiple of it (relative to the step's motion).
TEST(TetWarped, FreeMotionErrorFollowsItsTolerance) {
  const TetMesh mesh = test::ball_mesh(3, 3.0);
  double previous_error = 1e300;
  int previous_iterations = -1;
  for (const double tolerance : {1e-3, 1e-5, 1e-7}) {
    RandomStream random = RandomStream(8).child("warped_free_motion");
    BodyPair pair(mesh, select_core_nodes(mesh, 1.0), tolerance);
    const StrainedState start(mesh, random);
    pair.set(start.x, start.v, core_positions(pair.exact, mesh.rest_positions));
    pair.step();
    const double motion = (pair.exact.positions() - start.x).cwiseAbs().maxCoeff();
    const double error =
        (pair.warped.positions() - pair.exact.positions()).cwiseAbs().maxCoeff() / motion;
    EXPECT_LT(error, 10 * tolerance);
    EXPECT_LE(error, previous_error);
    EXPECT_GT(pair.warped.last_free_motion_iterations(), previous_iterations);
    previous_error = error;
    previous_iterations = pair.warped.last_free_motion_iterations();
  }
}

}  // namespace
}  // namespace filosim
