// Rows: the stopping measure of docs/architecture.md ("Response") case by case, the structural
// checks, and warm starting by key.
#include <gtest/gtest.h>

#include <limits>

#include "mechanics/constraint_row.h"
#include "mechanics/constraint_warm_start.h"

namespace filosim {
namespace {

constexpr auto kContact = ConstraintKind::contact;
constexpr auto kEquality = ConstraintKind::equality;

TEST(ConstraintRow, ResidualFollowsSignoriniAndScales) {
  EXPECT_EQ(row_residual(kContact, 0.3, 0.0, 1.0), 0.0);     // open, no force: satisfied
  EXPECT_EQ(row_residual(kContact, -0.25, 0.0, 1.0), 0.25);  // penetrating
  EXPECT_EQ(row_residual(kContact, 0.5, 2.0, 1.0), 0.5);     // pulling open with a force
  EXPECT_EQ(row_residual(kContact, -0.5, 2.0, 1.0), 0.5);
  EXPECT_EQ(row_residual(kEquality, -0.5, 0.0, 1.0), 0.5);
  EXPECT_EQ(row_residual(kEquality, 0.5, -3.0, 1.0), 0.5);
  EXPECT_EQ(row_residual(kEquality, 0.02, 0.0, 0.1), 0.002);  // 0.02 rad at radius 0.1 µm
}

TEST(ConstraintRow, ResidualIsNotANumberWhenAnInputIsNot) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(row_residual(kContact, 0.3, nan, 1.0)));  // would read as satisfied
  EXPECT_TRUE(std::isnan(row_residual(kContact, nan, 0.0, 1.0)));
  EXPECT_TRUE(std::isnan(row_residual(kEquality, inf, 0.0, 1.0)));
}

TEST(ConstraintRow, StructuralProblemsAreNamed) {
  std::vector<ConstraintRow> rows(4);
  rows[0].entries = {{0, 2, 1.0}, {1, 0, -1.0}};  // fine
  rows[1].entries = {{2, 0, 1.0}};                // no component 2
  rows[2].entries = {{1, 5, 1.0}};                // component 1 has 5 DoFs
  rows[2].block = 3;                              // and a contact has no block
  rows[3].kind = kEquality;
  rows[3].residual_scale = 0;
  const std::vector<Eigen::Index> dofs{3, 5};
  const std::vector<std::string> problems = structural_problems(rows, dofs);
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_NE(problems[0].find("row 1"), std::string::npos);
  EXPECT_NE(problems[0].find("component 2"), std::string::npos);
  EXPECT_NE(problems[1].find("row 2"), std::string::npos);
  EXPECT_NE(problems[2].find("DoF 5"), std::string::npos);
  EXPECT_NE(problems[3].find("residual_scale"), std::string::npos);
  rows.resize(1);
  EXPECT_TRUE(structural_problems(rows, dofs).empty());
}

TEST(ConstraintRow, ComponentsOfRows) {
  std::vector<ConstraintRow> rows(3);
  rows[0].entries = {{4, 0, 1.0}, {1, 0, 1.0}};
  rows[1].entries = {{2, 0, 1.0}};
  rows[2].entries = {{1, 1, 1.0}, {4, 2, 1.0}};
  const std::vector<Eigen::Index> which{0, 2};
  EXPECT_EQ(components_of(rows, which), (std::vector<int>{1, 4}));
}

TEST(ImpulseMemory, PersistingKeysStartFromTheLastImpulse) {
  std::vector<ConstraintRow> first(3), second(3);
  first[0].key = {1, 10, 2, 20, 0};
  first[1].key = {1, 11, 2, 20, 0};
  first[2].key = {0, 5, 3, 0, 1};  // a root row
  ImpulseMemory memory;
  memory.remember(first, (VecX(3) << 0.5, 0.25, -2.0).finished());
  second[0].key = first[2].key;       // persists, now first
  second[1].key = {1, 12, 2, 20, 0};  // new
  second[2].key = first[0].key;       // persists
  Eigen::Index matched = 0;
  const VecX start = memory.starting_impulse(second, &matched);
  EXPECT_EQ(matched, 2);
  EXPECT_EQ(start, (VecX(3) << -2.0, 0.0, 0.5).finished());
  const ConstraintKey other_row = {0, 5, 3, 0, 2};  // same root, another row: not the same key
  EXPECT_FALSE(other_row == first[2].key);
  EXPECT_NE(ConstraintKeyHash{}(other_row), ConstraintKeyHash{}(first[2].key));
}

}  // namespace
}  // namespace filosim
