// Gaps between surfaces and capsule chains against configurations with known distances.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/clearance.h"
#include "geometry/clearance_world.h"
#include "geometry/surface_extraction.h"
#include "small_meshes.h"

namespace filosim {
namespace {

using test::chain;

TEST(Clearance, BlocksAtAKnownDistance) {
  const TetMesh a = test::kuhn_block(2, 0.5), b = test::kuhn_block(2, 0.5, Vec3(1.3, 0.2, -0.4));
  const SurfaceIndex sa(a.rest_positions, extract_surface(a)),
      sb(b.rest_positions, extract_surface(b));
  EXPECT_NEAR(surface_gap(sa, sb, 1.0), 0.3, 1e-12);
  EXPECT_EQ(surface_gap(sa, sb, 0.25), kNoGap);  // beyond the limit
  const TetMesh c = test::kuhn_block(2, 0.5, Vec3(0.9, 0.2, 0.1));
  EXPECT_EQ(surface_gap(sa, SurfaceIndex(c.rest_positions, extract_surface(c)), 1.0), 0.0);
}

TEST(Clearance, CapsuleChainAboveABlock) {
  const TetMesh a = test::kuhn_block(2, 0.5);
  const SurfaceIndex s(a.rest_positions, extract_surface(a));
  // A chain rising from the top face, then running parallel to it at height 0.4.
  const Mat3X c =
      chain({Vec3(0.5, 0.5, 1.0), Vec3(0.5, 0.5, 1.4), Vec3(1.5, 0.5, 1.4), Vec3(2.5, 0.5, 1.4)});
  EXPECT_NEAR(chain_surface_gap(c, 0.15, 1, s, 1.0), 0.4 - 0.15, 1e-12);
  EXPECT_NEAR(chain_surface_gap(c, 0.15, 0, s, 1.0), -0.15, 1e-12);  // the root segment touches
  EXPECT_EQ(chain_surface_gap(c, 0.15, 1, s, 0.2), kNoGap);
}

TEST(Clearance, CrossingChains) {
  const Mat3X a = chain({Vec3(-1, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0)});
  const Mat3X b = chain({Vec3(0.3, -1, 0.5), Vec3(0.3, 1, 0.5)});
  EXPECT_NEAR(chain_chain_gap(a, 0.1, b, 0.15, 1.0), 0.5 - 0.25, 1e-12);
  EXPECT_EQ(chain_chain_gap(a, 0.1, b, 0.15, 0.2), kNoGap);
}

TEST(Clearance, ChainCurlingOntoItself) {
  // A square loop of side 1 whose last segment returns close to its first node.
  const Mat3X loop =
      chain({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(0, 0.2, 0)});
  // Segments 0 and 3 are 2 µm apart along the chain (from the end of 0 to the start of 3);
  // segment 3 ends 0.2 µm from segment 0's start.
  EXPECT_NEAR(chain_self_gap(loop, 0.05, 1.5, 1.0), 0.2 - 0.1, 1e-12);
  // Pairs closer than 2.5 along the chain are not compared.
  EXPECT_EQ(chain_self_gap(loop, 0.05, 2.5, 1.0), kNoGap);
}

TEST(ClearanceWorld, ContainmentAndProximityOfBodies) {
  ClearanceWorld world(0.01, true);
  const TetMesh big = test::kuhn_block(3, 1.0),
                inner = test::kuhn_block(1, 0.5, Vec3(1.2, 1.2, 1.2));
  world.add_body(0, big, extract_surface(big));
  const auto c = world.body_conflict(inner, extract_surface(inner));
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->cell, 0);
  EXPECT_EQ(c->gap_um, -kNoGap);
  const TetMesh near = test::kuhn_block(1, 0.5, Vec3(3.005, 0, 0));
  ASSERT_TRUE(world.body_conflict(near, extract_surface(near)).has_value());
  const TetMesh clear = test::kuhn_block(1, 0.5, Vec3(3.02, 0, 0));
  EXPECT_FALSE(world.body_conflict(clear, extract_surface(clear)).has_value());
  // A filopodium of cell 0 reaching over to where a new body would go.
  world.add_filopodium(0, 1, chain({Vec3(3, 1, 1), Vec3(3.5, 1, 1), Vec3(4, 1, 1)}), 0.1);
  const TetMesh onto = test::kuhn_block(1, 0.5, Vec3(3.8, 0.7, 0.7));
  const auto f = world.body_conflict(onto, extract_surface(onto));
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->with, Conflict::With::filopodium);
  EXPECT_EQ(f->filopodium, 1);
}

}  // namespace
}  // namespace filosim

namespace filosim {
namespace {

// A chain leaving the face x = 3 of the block [0, 3]³ along +x from (3, 1.5, 1.5): segments of
// 0.04 µm, thicker than long (radius 0.25 µm), then, if `back`, turning back into the block.
Mat3X chain_off_the_face(bool back) {
  Mat3X nodes(3, back ? 20 : 16);
  for (Eigen::Index i = 0; i < 16; ++i) nodes.col(i) = Vec3(3.0 + 0.04 * i, 1.5, 1.5);
  for (Eigen::Index i = 16; i < nodes.cols(); ++i)
    nodes.col(i) = Vec3(3.6 - 0.2 * (i - 15), 2.2, 1.5);
  return nodes;
}

TEST(ClearanceWorld, AFilopodiumIsCheckedAgainstItsOwnBodyBeyondItsRootOnlyWithSelfContacts) {
  const TetMesh block = test::kuhn_block(3, 1.0);
  const Surface surface = extract_surface(block);
  ClearanceWorld with_self(0.01, true), without(0.01, false);
  with_self.add_body(0, block, surface);
  without.add_body(0, block, surface);
  // The segments within radius + contact distance of the root lie on the surface by
  // construction; they do not count.
  EXPECT_FALSE(with_self.filopodium_conflict(0, chain_off_the_face(false), 0.25).has_value());
  // Curling back into its own body beyond the root counts, but only where same-cell contacts
  // are simulated.
  const auto c = with_self.filopodium_conflict(0, chain_off_the_face(true), 0.25);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->with, Conflict::With::body);
  EXPECT_FALSE(without.filopodium_conflict(0, chain_off_the_face(true), 0.25).has_value());
  // Another cell's body counts either way.
  EXPECT_TRUE(without.filopodium_conflict(1, chain_off_the_face(false), 0.25).has_value());
}

}  // namespace
}  // namespace filosim
