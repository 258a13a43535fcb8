// The projected search's points and their δ from running sums (mechanics/pgs_projected_path.h)
// against the projection and a fresh product q + W P(λ + s d) at every point of a halving path.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "common/random.h"
#include "mechanics/pgs_projected_path.h"
#include "random_lcp.h"

namespace filosim {
namespace {

// P(v): contacts clamped at zero, equalities as they are.
VecX projected(const LcpProblem& p, VecX v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (p.kinds[i] == ConstraintKind::contact) v[i] = std::max(v[i], 0.0);
  }
  return v;
}

TEST(ProjectedPath, PointsAndViolationsMatchAFreshProductAlongAHalvingPath) {
  RandomStream random = RandomStream(15).child("projected_path");
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Index m = 30, rank = 20;  // W singular, as on a redundant patch
    MatX b(m, rank);
    for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = random.normal();
    const MatX w = b * b.transpose();
    VecX q(m), impulse(m), direction(m);
    std::vector<ConstraintKind> kinds;
    for (Eigen::Index i = 0; i < m; ++i) {
      const bool contact = i % 5 != 0;
      kinds.push_back(contact ? ConstraintKind::contact : ConstraintKind::equality);
      q[i] = random.normal();
      // Pressed and open contacts, impulses that d pulls below zero at different s, and rows
      // d leaves alone (zero, as off the active set).
      impulse[i] = contact ? std::max(0.0, random.normal()) : random.normal();
      direction[i] = i % 7 == 3 ? 0.0 : 4 * random.normal();
    }
    const LcpProblem problem = test::dense_lcp(w, q, kinds);
    const VecX violation = violations(problem, impulse);
    ProjectedPath path(problem, impulse, violation, direction);
    int clamped_somewhere = 0;
    for (double s = 1.0; s > 1e-4; s *= 0.5) {
      VecX point, delta;
      path.at(s, point, delta);
      const VecX expected = projected(problem, impulse + s * direction);
      EXPECT_EQ(point, expected) << "trial " << trial << ", s = " << s;
      const VecX fresh = violations(problem, expected);
      EXPECT_LT((delta - fresh).cwiseAbs().maxCoeff(), 1e-12 * (1 + fresh.cwiseAbs().maxCoeff()))
          << "trial " << trial << ", s = " << s;
      clamped_somewhere += (expected.array() == 0 && (impulse + s * direction).array() < 0).count();
    }
    EXPECT_GT(clamped_somewhere, 0);  // the case the running sums are for
  }
}

}  // namespace
}  // namespace filosim
