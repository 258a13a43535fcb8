// The exact reference solver against closed forms: a 2-row problem solved by hand in each of
// its active sets, planted solutions (random_lcp.h), redundant rows, and infeasibility.
#include <gtest/gtest.h>

#include "random_lcp.h"
#include "support/lcp_enumeration.h"

namespace filosim {
namespace {

constexpr auto kContact = ConstraintKind::contact;
constexpr auto kEquality = ConstraintKind::equality;

// W = [[2, 1], [1, 2]]: both pressed when q = (−3, −3): λ = (1, 1); only the first when
// q = (−2, 2): λ = (1, 0), δ = (0, 3); none when q ≥ 0.
TEST(LcpEnumeration, TwoContactsByHand) {
  const MatX w = (MatX(2, 2) << 2, 1, 1, 2).finished();
  struct Case {
    VecX q, lambda, delta;
  };
  const Case cases[] = {
      {(VecX(2) << -3, -3).finished(), (VecX(2) << 1, 1).finished(), VecX::Zero(2)},
      {(VecX(2) << -2, 2).finished(), (VecX(2) << 1, 0).finished(), (VecX(2) << 0, 3).finished()},
      {(VecX(2) << 1, 2).finished(), VecX::Zero(2), (VecX(2) << 1, 2).finished()},
  };
  for (const Case& c : cases) {
    const ExactLcpSolution s =
        solve_lcp_by_enumeration(test::dense_lcp(w, c.q, {kContact, kContact}));
    ASSERT_TRUE(s.solvable);
    EXPECT_LE((s.impulse - c.lambda).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LE((s.violation - c.delta).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(LcpEnumeration, EqualityRowTakesAnySign) {
  // One equality (λ free) and one contact on the same W: the equality pulls (λ < 0).
  const MatX w = (MatX(2, 2) << 2, 1, 1, 2).finished();
  const VecX q = (VecX(2) << 2, 1).finished();
  const ExactLcpSolution s = solve_lcp_by_enumeration(test::dense_lcp(w, q, {kEquality, kContact}));
  ASSERT_TRUE(s.solvable);
  EXPECT_NEAR(s.impulse[0], -1, 1e-14);
  EXPECT_EQ(s.impulse[1], 0);
  EXPECT_NEAR(s.violation[1], 0, 1e-14);  // δ₂ = 1 − 1 = 0: just touching, not penetrating
}

TEST(LcpEnumeration, FindsPlantedSolutionsIncludingRedundantRows) {
  RandomStream root(51);
  for (int rank : {-1, 3}) {
    for (int n = 0; n < 30; ++n) {
      RandomStream r = root.child("problem", static_cast<std::uint64_t>(n));
      test::LcpShape shape;
      shape.contacts = 7;
      shape.equality_blocks = {3, 1};
      shape.rank = rank;
      const test::PlantedLcp planted = test::planted_lcp(r, shape);
      const ExactLcpSolution s = solve_lcp_by_enumeration(planted.problem);
      ASSERT_TRUE(s.solvable) << n;
      EXPECT_LE((s.violation - planted.violation).cwiseAbs().maxCoeff(), 1e-12) << n;
      if (rank < 0) {  // unique λ only when W is nonsingular
        EXPECT_LE((s.impulse - planted.impulse).cwiseAbs().maxCoeff(),
                  1e-9 * planted.impulse.cwiseAbs().maxCoeff())
            << n;
      }
    }
  }
}

TEST(LcpEnumeration, ReportsInfeasibleProblems) {
  // Two contacts against one DoF from opposite sides (W = [[1, −1], [−1, 1]]) asking for more
  // room than there is: q₁ + q₂ < 0.
  const MatX w = (MatX(2, 2) << 1, -1, -1, 1).finished();
  EXPECT_FALSE(solve_lcp_by_enumeration(
                   test::dense_lcp(w, (VecX(2) << -0.01, 0.005).finished(), {kContact, kContact}))
                   .solvable);
  EXPECT_TRUE(solve_lcp_by_enumeration(
                  test::dense_lcp(w, (VecX(2) << -0.01, 0.015).finished(), {kContact, kContact}))
                  .solvable);
}

TEST(LcpEnumeration, RefusesMoreThanTwentyContacts) {
  const Eigen::Index m = 21;
  EXPECT_THROW(solve_lcp_by_enumeration(test::dense_lcp(MatX::Identity(m, m), VecX::Ones(m),
                                                        std::vector<ConstraintKind>(m, kContact))),
               std::invalid_argument);
}

}  // namespace
}  // namespace filosim
