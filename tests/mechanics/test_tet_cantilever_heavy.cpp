// The cantilever of tet_test_cantilever.h refined until linear tetrahedra come within 5 % of
// Timoshenko (12 cells across, 20k nodes), and the paper's ν = 0.45, which locks more.
#include <gtest/gtest.h>

#include "tet_test_cantilever.h"

namespace filosim {
namespace {

TEST(TetCantileverHeavy, FinestBarIsWithinFivePercentOfTimoshenko) {
  test::expect_cantilever_convergence({4, 8, 12}, 0.3, 0.05);
}

TEST(TetCantileverHeavy, PaperPoissonRatioConvergesMoreSlowly) {
  test::expect_cantilever_convergence({4, 8, 12}, 0.45, 0.12);
}

}  // namespace
}  // namespace filosim
