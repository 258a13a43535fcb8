// The self-pair filters (neighbouring segments, a root against its own body) and the pair
// classes: each class switched on alone finds exactly its own pairs.
#include <gtest/gtest.h>

#include <map>
#include <tuple>

#include "collision/proximity_layer.h"
#include "common/error.h"
#include "test_shapes.h"

namespace filosim {
namespace {

CollisionClasses only_self() { return {false, false, false, true, false}; }

// A hairpin: out along +x, a half circle of radius `bend`, back along −x.
Mat3X hairpin(int leg_segments, double segment_um, double bend) {
  std::vector<Vec3> p;
  for (int i = 0; i <= leg_segments; ++i) p.emplace_back(i * segment_um, 0, 0);
  const double end = leg_segments * segment_um;
  const int arc = static_cast<int>(std::ceil(M_PI * bend / segment_um));
  for (int i = 1; i <= arc; ++i) {
    const double a = M_PI * i / arc;
    p.emplace_back(end + bend * std::sin(a), bend * (1 - std::cos(a)), 0);
  }
  for (int i = 1; i <= leg_segments; ++i) p.emplace_back(end - i * segment_um, 2 * bend, 0);
  Mat3X x(3, static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) x.col(static_cast<Eigen::Index>(i)) = p[i];
  return x;
}

TEST(ChainFilter, StraightChainsReportNoSelfPair) {
  // Short segments and thick capsules: segments several apart along the chain still overlap
  // within the alarm distance, and none may be reported.
  for (const auto& [radius, segment] : {std::pair{0.15, 0.25}, {0.3, 0.1}, {0.05, 0.4}}) {
    ProximityLayer layer({0.3, only_self()});
    layer.add_chain(1, radius,
                    test::straight_chain(Vec3(1, 2, 3), Vec3(1, 1, 0).normalized(), 40, segment));
    EXPECT_TRUE(layer.detect().empty()) << "radius " << radius << ", segment " << segment;
  }
}

TEST(ChainFilter, ChainBentBackOntoItselfReportsTheFacingLegs) {
  // Legs 0.5 apart: the capsules (r = 0.15) face each other at a gap of 0.2.
  const Mat3X x = hairpin(12, 0.25, 0.25);
  ProximityLayer layer({0.3, only_self()});
  const int chain = layer.add_chain(
      1, 0.15,
      test::straight_chain(Vec3::Zero(), Vec3::UnitX(), static_cast<int>(x.cols()) - 1, 0.25));
  EXPECT_TRUE(layer.detect().empty());
  layer.set_positions(chain, x);  // bend it: the refitted tree must see the new pairs
  const auto& contacts = layer.detect();
  ASSERT_FALSE(contacts.empty());
  for (const Contact& c : contacts) {
    EXPECT_EQ(c.pair_class, PairClass::self);
    EXPECT_EQ(c.a.component, chain);
    EXPECT_EQ(c.b.component, chain);
    EXPECT_LT(c.a.primitive, c.b.primitive);
    EXPECT_GT(c.b.primitive - c.a.primitive, 2);
  }
  // Straight leg segments face each other across 0.5: gap 0.5 − 2r.
  bool across = false;
  for (const Contact& c : contacts) {
    // Segment s of the first leg faces segment (segments − 1 − s) of the second.
    if (c.a.primitive < 10 && c.a.primitive + c.b.primitive == static_cast<int>(x.cols()) - 2) {
      EXPECT_NEAR(c.gap_um, 0.2, 1e-12);
      EXPECT_LT((c.normal - Vec3::UnitY()).norm(), 1e-12);
      across = true;
    }
  }
  EXPECT_TRUE(across);
}

class RootFilter : public ::testing::Test {
 protected:
  const test::TestBody body = test::ellipsoid_body(3, Vec3(3, 3, 3), Vec3::Zero());
  // Rooted on the surface at the top, leaving along the normal.
  const Mat3X chain = test::straight_chain(Vec3(0, 0, 2.99), Vec3::UnitZ(), 8, 0.25);
};

TEST_F(RootFilter, TheRootSegmentIgnoresTheTrianglesAroundTheRoot) {
  ProximityLayer filtered({0.3, only_self()});
  const int b = filtered.add_body(1, body.surface, body.positions);
  filtered.add_chain(1, 0.15, chain, {b, -1});
  for (const Contact& c : filtered.detect()) EXPECT_NE(c.b.primitive, 0) << "gap " << c.gap_um;
  // Without its root the chain's first segment touches the body.
  ProximityLayer unrooted({0.3, only_self()});
  unrooted.add_body(1, body.surface, body.positions);
  unrooted.add_chain(1, 0.15, chain);
  int root_pairs = 0;
  for (const Contact& c : unrooted.detect()) root_pairs += c.b.primitive == 0;
  EXPECT_GT(root_pairs, 0);
}

TEST_F(RootFilter, BeyondTheRootTheOwnBodyCounts) {
  ProximityLayer layer({0.3, only_self()});
  const int b = layer.add_body(1, body.surface, body.positions);
  const int c = layer.add_chain(1, 0.15, chain, {b, -1});
  // Bend the chain down onto the body's side: its tip segments come within the alarm distance.
  Mat3X bent = chain;
  for (int i = 1; i < bent.cols(); ++i) {
    const double a = 0.35 * i;
    bent.col(i) = 3.4 * Vec3(std::sin(a), 0, std::cos(a));
  }
  layer.set_positions(c, bent);
  int beyond = 0;
  for (const Contact& k : layer.detect()) {
    EXPECT_EQ(k.pair_class, PairClass::self);
    if (k.a.component == b && k.b.primitive > 0) ++beyond;
  }
  EXPECT_GT(beyond, 0);
}

// Two cells with two filopodia each and a floor, arranged so that every class has pairs.
class EveryClass : public ::testing::Test {
 protected:
  test::TestBody a = test::ellipsoid_body(3, Vec3(3, 3, 3), Vec3::Zero());
  test::TestBody b = test::ellipsoid_body(3, Vec3(3, 3, 3), Vec3(6.15, 0, 0));
  std::vector<Mat3X> chains{
      test::straight_chain(Vec3(0, 0, 2.99), Vec3::UnitZ(), 10, 0.25),    // cell 1
      test::straight_chain(Vec3(0.5, 0, 2.94), Vec3::UnitZ(), 10, 0.25),  // cell 1
      polyline({{6.15, 0, 2.99}, {6.15, 0, 4.2}, {0.9, 0, 4.2}}),         // cell 2
      polyline({{6.15, 0, -2.99}, {6.15, 0, -3.3}, {-0.5, 0, -3.3}}),     // cell 2
  };
  const int chain_cell[4] = {1, 1, 2, 2};
  ObstacleSpec floor;

  static Mat3X polyline(const std::vector<Vec3>& corners) {
    std::vector<Vec3> p{corners[0]};
    for (std::size_t k = 1; k < corners.size(); ++k) {
      const int n = static_cast<int>(std::ceil((corners[k] - corners[k - 1]).norm() / 0.25));
      for (int i = 1; i <= n; ++i)
        p.push_back(corners[k - 1] + (corners[k] - corners[k - 1]) * i / n);
    }
    Mat3X x(3, static_cast<Eigen::Index>(p.size()));
    for (std::size_t i = 0; i < p.size(); ++i) x.col(static_cast<Eigen::Index>(i)) = p[i];
    return x;
  }

  using Key = std::tuple<int, int, int, int>;
  std::map<Key, Contact> detect(const CollisionClasses& classes) {
    ProximityLayer layer({0.3, classes});
    const int ia = layer.add_body(1, a.surface, a.positions);
    const int ib = layer.add_body(2, b.surface, b.positions);
    for (int k = 0; k < 4; ++k) {
      layer.add_chain(chain_cell[k], 0.15, chains[k], {k < 2 ? ia : ib, -1});
    }
    if (classes.obstacle) {
      floor.shape = ObstacleShape::plane;
      floor.point_um = Vec3(0, 0, -3.7);
      floor.normal = Vec3::UnitZ();
      layer.add_obstacle(floor);
    }
    std::map<Key, Contact> out;
    for (const Contact& c : layer.detect()) {
      out[{c.a.component, c.a.primitive, c.b.component, c.b.primitive}] = c;
    }
    return out;
  }
};

TEST_F(EveryClass, EachClassAloneFindsExactlyItsPairs) {
  const auto all = detect({true, true, true, true, true});
  const std::pair<PairClass, CollisionClasses> alone[] = {
      {PairClass::body_body, {true, false, false, false, false}},
      {PairClass::body_filopodium, {false, true, false, false, false}},
      {PairClass::filopodium_filopodium, {false, false, true, false, false}},
      {PairClass::self, {false, false, false, true, false}},
      {PairClass::obstacle, {false, false, false, false, true}},
  };
  std::size_t total = 0;
  for (const auto& [cls, classes] : alone) {
    const auto only = detect(classes);
    EXPECT_FALSE(only.empty()) << to_string(cls);
    std::size_t of_class = 0;
    for (const auto& [key, c] : all) {
      if (c.pair_class != cls) continue;
      ++of_class;
      const auto it = only.find(key);
      ASSERT_NE(it, only.end()) << to_string(cls);
      EXPECT_EQ(it->second.gap_um, c.gap_um);
    }
    for (const auto& [key, c] : only) EXPECT_EQ(c.pair_class, cls);
    EXPECT_EQ(only.size(), of_class) << to_string(cls);
    total += of_class;
  }
  EXPECT_EQ(total, all.size());
}

TEST(LayerInput, NonFinitePositionsAreReportedNotIgnored) {
  ProximityLayer layer({0.3, only_self()});
  const int chain =
      layer.add_chain(1, 0.15, test::straight_chain(Vec3::Zero(), Vec3::UnitX(), 4, 0.25));
  Mat3X x = test::straight_chain(Vec3::Zero(), Vec3::UnitX(), 4, 0.25);
  x(1, 2) = std::nan("");
  EXPECT_THROW(layer.set_positions(chain, x), NumericalError);
  EXPECT_THROW(layer.set_positions(chain, Mat3X::Zero(3, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace filosim
