// The narrowphase's early rejection (internal/separation.h) against the exact closest points: a
// pair it calls apart is farther than the reach, on random triangles and segments near each
// other, and it calls most clearly separated pairs apart (else it saves nothing).
#include <gtest/gtest.h>

#include <array>

#include "collision/internal/separation.h"
#include "common/random.h"
#include "geometry/closest_points.h"

namespace filosim {
namespace {

constexpr double kReach = 0.3;

// A point within `spread` of `centre` in every coordinate.
Vec3 near(RandomStream& rng, const Vec3& centre, double spread) {
  return centre + Vec3(rng.uniform(-spread, spread), rng.uniform(-spread, spread),
                       rng.uniform(-spread, spread));
}

// Random primitives of about 0.5 µm, an N-point one (a segment: 2, a triangle: 3) and a
// triangle, whose centres are up to 1.5 µm apart: many overlap, many are apart by a little
// more or less than the reach. `distance` is the exact closest-points distance of the pair.
template <std::size_t N, class Distance>
void expect_rejected_pairs_beyond_the_reach(int seed, Distance distance) {
  RandomStream rng(seed);
  int rejected = 0, beyond = 0;
  for (int k = 0; k < 100000; ++k) {
    const Vec3 ca = near(rng, Vec3(20, 20, 10), 0.5);
    const Vec3 cb = near(rng, ca, 1.5);
    std::array<Vec3, N> a;
    for (Vec3& v : a) v = near(rng, ca, 0.5);
    const TriangleVertices b{near(rng, cb, 0.5), near(rng, cb, 0.5), near(rng, cb, 0.5)};
    const double d = distance(a, b);
    if (d > 1.01 * kReach) ++beyond;
    if (!certainly_apart(a, b, kReach)) continue;
    ++rejected;
    ASSERT_GE(d, kReach) << "pair " << k;
  }
  EXPECT_GT(rejected, beyond / 2);
}

TEST(Separation, TrianglePairsItRejectsAreBeyondTheReach) {
  expect_rejected_pairs_beyond_the_reach<3>(7, [](const auto& a, const TriangleVertices& b) {
    return closest_triangle_triangle(a[0], a[1], a[2], b[0], b[1], b[2]).distance;
  });
}

TEST(Separation, SegmentTrianglePairsItRejectsAreBeyondTheReach) {
  expect_rejected_pairs_beyond_the_reach<2>(11, [](const auto& s, const TriangleVertices& t) {
    return closest_segment_triangle(s[0], s[1], t[0], t[1], t[2]).distance;
  });
}

// Touching and degenerate primitives are never rejected.
TEST(Separation, DegenerateAndTouchingPairsAreKept) {
  const TriangleVertices t{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  const TriangleVertices line{Vec3(0, 0, 0.2), Vec3(1, 0, 0.2), Vec3(2, 0, 0.2)};  // no area
  const std::array<Vec3, 2> point{Vec3(0.2, 0.2, 0.25), Vec3(0.2, 0.2, 0.25)};
  EXPECT_FALSE(certainly_apart(line, t, kReach));
  EXPECT_FALSE(certainly_apart(t, line, kReach));
  EXPECT_FALSE(certainly_apart(point, t, kReach));
  EXPECT_FALSE(certainly_apart(t, t, kReach));
  const std::array<Vec3, 2> above{Vec3(0.2, 0.2, 0.31), Vec3(0.3, 0.2, 0.5)};
  EXPECT_TRUE(certainly_apart(above, t, kReach));
}

}  // namespace
}  // namespace filosim
