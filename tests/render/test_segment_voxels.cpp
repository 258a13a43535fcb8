// The centreline walk of the filopodium masks: a 6-connected chain from the voxel of one end to
// the voxel of the other that holds every voxel the segment passes through, and nothing the
// segment does not touch.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "render/segment_voxels.h"

namespace filosim {
namespace {

using Voxel = std::tuple<int, int, int>;

// The paper's voxel (scenes/paper/two_cells.toml), 0.126 x 0.126 x 1.0 um.
VoxelGridGeometry paper_grid() {
  VoxelGridGeometry g;
  g.origin_um = Vec3(-0.3, 0.2, -1.0);
  g.voxel_size_um = Vec3(0.126, 0.126, 1.0);
  g.size = Vec3i(40, 30, 6);
  return g;
}

std::vector<Voxel> walk(const VoxelGridGeometry& g, const Vec3& a, const Vec3& b) {
  std::vector<Voxel> out;
  for_each_voxel_on_segment(g, a, b, [&](int i, int j, int k) { out.emplace_back(i, j, k); });
  return out;
}

Voxel voxel_of(const VoxelGridGeometry& g, const Vec3& p) {
  const Vec3 u = (p - g.origin_um).cwiseQuotient(g.voxel_size_um);
  return {static_cast<int>(std::floor(u.x())), static_cast<int>(std::floor(u.y())),
          static_cast<int>(std::floor(u.z()))};
}

// Distance from the segment to the closed box of voxel v, by bisection on the convex distance
// along the segment (accurate to far below the tolerance the test uses).
double distance_to_voxel(const VoxelGridGeometry& g, const Voxel& v, const Vec3& a, const Vec3& b) {
  const Vec3 lo =
      g.origin_um +
      Vec3(std::get<0>(v), std::get<1>(v), std::get<2>(v)).cwiseProduct(g.voxel_size_um);
  const Vec3 hi = lo + g.voxel_size_um;
  const auto d = [&](double t) {
    const Vec3 p = a + t * (b - a);
    return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
  };
  double l = 0.0, h = 1.0;
  for (int it = 0; it < 200; ++it) {
    const double m1 = l + (h - l) / 3.0, m2 = h - (h - l) / 3.0;
    if (d(m1) < d(m2))
      h = m2;
    else
      l = m1;
  }
  return std::min({d(0.0), d(1.0), d(0.5 * (l + h))});
}

void expect_face_connected_chain(const std::vector<Voxel>& w) {
  for (std::size_t s = 1; s < w.size(); ++s) {
    const int steps = std::abs(std::get<0>(w[s]) - std::get<0>(w[s - 1])) +
                      std::abs(std::get<1>(w[s]) - std::get<1>(w[s - 1])) +
                      std::abs(std::get<2>(w[s]) - std::get<2>(w[s - 1]));
    EXPECT_EQ(steps, 1) << "step " << s;
  }
  EXPECT_EQ(std::set<Voxel>(w.begin(), w.end()).size(), w.size()) << "a voxel visited twice";
}

TEST(SegmentVoxels, RandomSegmentsGiveAFaceConnectedChainOfEveryVoxelCrossed) {
  const VoxelGridGeometry g = paper_grid();
  const Vec3 lo = g.origin_um,
             hi = g.origin_um + g.voxel_size_um.cwiseProduct(g.size.cast<double>());
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto inside = [&] {
    return Vec3(lo + (hi - lo).cwiseProduct(Vec3(unit(rng), unit(rng), unit(rng))));
  };
  for (int c = 0; c < 300; ++c) {
    const Vec3 a = inside(), b = c % 3 == 0 ? Vec3(a + 0.05 * (inside() - a)) : inside();
    const std::vector<Voxel> w = walk(g, a, b);
    ASSERT_FALSE(w.empty());
    EXPECT_EQ(w.front(), voxel_of(g, a));
    EXPECT_EQ(w.back(), voxel_of(g, b));
    expect_face_connected_chain(w);
    const std::set<Voxel> visited(w.begin(), w.end());
    for (const Voxel& v : w) EXPECT_LT(distance_to_voxel(g, v, a, b), 1e-9);
    // Every point of the segment lies in a visited voxel.
    for (int s = 0; s <= 2000; ++s) {
      const Vec3 p = a + (s / 2000.0) * (b - a);
      EXPECT_TRUE(visited.count(voxel_of(g, p))) << "case " << c << ", point " << s;
    }
  }
}

// Through a voxel corner exactly (lateral diagonal and the 3D diagonal of a cubic grid): the
// walk crosses one face at a time, so it stays 6-connected, visiting voxels the segment only
// touches at their edge.
TEST(SegmentVoxels, ThroughACornerTheWalkCrossesOneFaceAtATime) {
  VoxelGridGeometry g;
  g.voxel_size_um = Vec3::Constant(0.5);
  g.size = Vec3i(8, 8, 8);
  const std::vector<Voxel> w = walk(g, Vec3(0.25, 0.25, 0.25), Vec3(1.75, 1.75, 1.75));
  EXPECT_EQ(w.front(), Voxel(0, 0, 0));
  EXPECT_EQ(w.back(), Voxel(3, 3, 3));
  EXPECT_EQ(w.size(), 10u);  // 1 + 3 + 3 + 3 face crossings
  expect_face_connected_chain(w);
  EXPECT_EQ(w[1], Voxel(1, 0, 0));  // axis order x, y, z at a tie
  const std::vector<Voxel> lateral = walk(g, Vec3(0.25, 0.25, 1.1), Vec3(1.25, 1.25, 1.1));
  EXPECT_EQ(lateral, (std::vector<Voxel>{{0, 0, 2}, {1, 0, 2}, {1, 1, 2}, {2, 1, 2}, {2, 2, 2}}));
}

// A segment on a voxel face belongs to the voxels above it (half-open voxels): one layer, not
// two.
TEST(SegmentVoxels, ASegmentOnAFaceVisitsOneLayer) {
  const VoxelGridGeometry g = paper_grid();
  const std::vector<Voxel> w = walk(g, Vec3(0.0, 1.0, 1.0), Vec3(4.0, 1.0, 1.0));
  ASSERT_FALSE(w.empty());
  for (const Voxel& v : w) EXPECT_EQ(std::get<2>(v), 2);
  EXPECT_EQ(w.front(), voxel_of(g, Vec3(0.0, 1.0, 1.0)));
  EXPECT_EQ(w.back(), voxel_of(g, Vec3(4.0, 1.0, 1.0)));
  expect_face_connected_chain(w);
}

// Only the part inside the grid is walked; far-away or non-finite ends are harmless.
TEST(SegmentVoxels, SegmentsLeavingTheGridAreClipped) {
  const VoxelGridGeometry g = paper_grid();
  const Vec3 a(1.0, 1.0, 0.5), far(1e12, 1.0, 0.5);
  const std::vector<Voxel> w = walk(g, a, far);
  ASSERT_FALSE(w.empty());
  EXPECT_EQ(w.front(), voxel_of(g, a));
  EXPECT_EQ(w.back(), Voxel(g.size.x() - 1, std::get<1>(w.front()), std::get<2>(w.front())));
  expect_face_connected_chain(w);
  EXPECT_EQ(walk(g, far, a), std::vector<Voxel>(w.rbegin(), w.rend()));
  EXPECT_TRUE(walk(g, Vec3(-5, -5, -5), Vec3(-4, 20, -5)).empty());  // misses the grid
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(walk(g, a, Vec3(nan, 1.0, 0.5)).empty());
  EXPECT_TRUE(walk(g, a, Vec3(std::numeric_limits<double>::infinity(), 1.0, 0.5)).empty());
}

}  // namespace
}  // namespace filosim
