// Point location and barycentric embedding.
#include <gtest/gtest.h>

#include "common/random.h"
#include "geometry/tet_locator.h"
#include "geometry/tet_mesh_measures.h"
#include "small_meshes.h"

namespace filosim {
namespace {

TEST(TetLocator, FindsTheContainingTetAndReproducesThePoint) {
  const TetMesh block = test::kuhn_block(4, 0.5, Vec3(-1, 2, 0.5));
  const TetLocator locator(block);
  RandomStream r = RandomStream(12).child("locate");
  for (int i = 0; i < 500; ++i) {
    const Vec3 p = Vec3(-1, 2, 0.5) + 2.0 * Vec3(r.uniform(), r.uniform(), r.uniform());
    const auto e = locator.locate(p);
    ASSERT_TRUE(e.has_value());
    EXPECT_GE(e->barycentric.minCoeff(), -1e-12);
    EXPECT_NEAR(e->barycentric.sum(), 1.0, 1e-14);
    EXPECT_LT((embedded_position(block.rest_positions, block.tets, *e) - p).norm(), 1e-12);
  }
  EXPECT_FALSE(locator.locate(Vec3(-1.01, 2.5, 1.0)).has_value());
  EXPECT_FALSE(locator.locate(Vec3(0, 0, 0)).has_value());
  // A node is found (in one of its tets) with one coordinate 1.
  const auto corner = locator.locate(block.rest_positions.col(0));
  ASSERT_TRUE(corner.has_value());
  EXPECT_NEAR(corner->barycentric.maxCoeff(), 1.0, 1e-12);
}

TEST(TetLocator, EmbeddingFollowsDeformation) {
  // An affine map moves embedded points by the same map: barycentric coordinates are affine.
  const TetMesh block = test::kuhn_block(2, 1.0);
  const TetLocator locator(block);
  Mat3 a;
  a << 1.2, 0.1, 0, -0.2, 0.9, 0.3, 0.05, 0, 1.1;
  const Vec3 shift(3, -1, 2);
  const Mat3X moved = (a * block.rest_positions).colwise() + shift;
  const Vec3 p(0.3, 1.7, 0.9);
  const auto e = locator.locate(p);
  ASSERT_TRUE(e.has_value());
  EXPECT_LT((embedded_position(moved, block.tets, *e) - (a * p + shift)).norm(), 1e-12);
}

}  // namespace
}  // namespace filosim
