// The bounding-volume hierarchy finds exactly the overlapping boxes that brute force finds.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "common/random.h"
#include "geometry/aabb_tree.h"

namespace filosim {
namespace {

std::vector<Box3> random_boxes(RandomStream& r, int n, double size) {
  std::vector<Box3> boxes;
  for (int i = 0; i < n; ++i) {
    const Vec3 lo(r.uniform(0, 10), r.uniform(0, 10), r.uniform(0, 10));
    boxes.emplace_back(lo, lo + Vec3(r.uniform(0, size), r.uniform(0, size), r.uniform(0, size)));
  }
  return boxes;
}

TEST(AabbTree, QueryFindsExactlyTheOverlappingBoxes) {
  RandomStream r = RandomStream(3).child("aabb");
  const std::vector<Box3> boxes = random_boxes(r, 500, 1.0);
  const AabbTree tree(boxes);
  for (int q = 0; q < 50; ++q) {
    const Box3 query = random_boxes(r, 1, 3.0)[0];
    std::set<int> found, expected;
    tree.query(query, [&](int i) { EXPECT_TRUE(found.insert(i).second) << "visited twice"; });
    for (int i = 0; i < 500; ++i) {
      if (boxes[static_cast<std::size_t>(i)].intersects(query)) expected.insert(i);
    }
    EXPECT_EQ(found, expected);
  }
}

TEST(AabbTree, PairsMatchBruteForce) {
  RandomStream r = RandomStream(4).child("aabb");
  const std::vector<Box3> a = random_boxes(r, 200, 1.0), b = random_boxes(r, 150, 1.5);
  std::set<std::pair<int, int>> found, expected;
  query_pairs(AabbTree(a), AabbTree(b), [&](int i, int j) { found.insert({i, j}); });
  for (int i = 0; i < 200; ++i) {
    for (int j = 0; j < 150; ++j) {
      if (a[static_cast<std::size_t>(i)].intersects(b[static_cast<std::size_t>(j)]))
        expected.insert({i, j});
    }
  }
  EXPECT_FALSE(expected.empty());
  EXPECT_EQ(found, expected);
}

TEST(AabbTree, EmptyTreeFindsNothing) {
  const AabbTree tree{std::vector<Box3>{}};
  int visits = 0;
  tree.query(Box3(Vec3::Zero(), Vec3::Ones()), [&](int) { ++visits; });
  EXPECT_EQ(visits, 0);
  EXPECT_TRUE(tree.empty());
}

}  // namespace
}  // namespace filosim
