// Which contacts a step makes rows of (collision/contact_set.h): the pairs held from the step's
// start are measured again at the new positions by the layer's own routines (those with a
// filopodium whose normal turned keep their start's linearisation), a pair found again is not
// doubled, and each triangle keeps its nearest pair between two surfaces
// (internal/nearest_pairs.h).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <map>
#include <tuple>

#include "collision/contact_set.h"
#include "collision/internal/nearest_pairs.h"
#include "common/random.h"
#include "test_shapes.h"

namespace filosim {
namespace {

using PairKey = std::tuple<int, int, int, int>;

PairKey key_of(const Contact& c) {
  return {c.a.component, c.a.primitive, c.b.component, c.b.primitive};
}

ContactSide side(int component, int primitive, PrimitiveKind kind) {
  ContactSide s;
  s.component = component;
  s.primitive = primitive;
  s.kind = kind;
  s.node_count = kind == PrimitiveKind::triangle ? 3 : kind == PrimitiveKind::segment ? 2 : 0;
  return s;
}

Contact triangles(int ta, int tb, double gap) {
  Contact c;
  c.a = side(0, ta, PrimitiveKind::triangle);
  c.b = side(1, tb, PrimitiveKind::triangle);
  c.gap_um = gap;
  return c;
}

TEST(NearestPairs, EachTriangleKeepsItsNearestPairAndOtherKindsStay) {
  Contact capsule;
  capsule.a = side(0, 7, PrimitiveKind::triangle);
  capsule.b = side(2, 0, PrimitiveKind::segment);
  capsule.gap_um = 0.5;
  std::vector<Contact> contacts = {
      triangles(0, 0, 0.10),  // a0's nearest is a0-b1; b0's nearest is a1-b0: dropped
      triangles(0, 1, 0.05),  // nearest of a0 (and of b1)
      capsule,                // not between two surfaces: kept
      triangles(1, 0, 0.02),  // nearest of a1 and b0
      triangles(1, 1, 0.08),  // neither's nearest: dropped
      triangles(2, 2, -0.3),  // alone: kept
  };
  keep_nearest_triangle_pairs(contacts);
  ASSERT_EQ(contacts.size(), 4u);
  EXPECT_EQ(contacts[0].a.primitive, 0);
  EXPECT_EQ(contacts[0].b.primitive, 1);
  EXPECT_EQ(contacts[1].b.kind, PrimitiveKind::segment);
  EXPECT_EQ(contacts[2].a.primitive, 1);
  EXPECT_EQ(contacts[2].b.primitive, 0);
  EXPECT_EQ(contacts[3].gap_um, -0.3);
}

TEST(NearestPairs, AnEmptyOrTrianglelessListIsUnchanged) {
  std::vector<Contact> none;
  keep_nearest_triangle_pairs(none);
  EXPECT_TRUE(none.empty());
  Contact wall;
  wall.a = side(0, 3, PrimitiveKind::triangle);
  wall.b = side(5, 0, PrimitiveKind::obstacle);
  std::vector<Contact> one = {wall, wall};
  keep_nearest_triangle_pairs(one);
  EXPECT_EQ(one.size(), 2u);
}

// Two bodies and a filopodium of a third cell, 0.1 µm apart along x at the start.
class HeldPairs : public ::testing::Test {
 protected:
  static constexpr double kAlarm = 0.3;
  const test::TestBody a = test::ellipsoid_body(2, Vec3(2, 1.5, 1.5), Vec3(-2.05, 0, 0));
  const test::TestBody b = test::ellipsoid_body(2, Vec3(2, 1.5, 1.5), Vec3(2.05, 0, 0));
  const Mat3X chain = test::straight_chain(Vec3(-1, 0, 1.45), Vec3::UnitX(), 8, 0.25);

  std::unique_ptr<ProximityLayer> layer(double alarm) const {
    auto l = std::make_unique<ProximityLayer>(
        ProximitySettings{alarm, CollisionClasses{true, true, true, false, false}});
    l->add_body(1, a.surface, a.positions);
    l->add_body(2, b.surface, b.positions);
    l->add_chain(3, 0.1, chain);
    return l;
  }
  // The start positions moved: b by `shift`, the chain by `lift`.
  void move(ProximityLayer& l, const Vec3& shift, const Vec3& lift) const {
    l.set_positions(0, a.positions);
    l.set_positions(1, b.positions.colwise() + shift);
    l.set_positions(2, chain.colwise() + lift);
  }
};

// Moved apart beyond the alarm distance, every held pair is still a contact, with the points,
// normal and gap a layer that sees that far measures there: the same routines, not the records
// moved by their weights.
TEST_F(HeldPairs, AreMeasuredAgainWhereDetectionNoLongerSeesThem) {
  ContactSet set(layer(kAlarm));
  set.hold();
  ASSERT_GT(set.held().size(), 10u);
  const Vec3 shift(0.5, 0.02, -0.01), lift(0.01, 0.03, 0.45);
  move(set.layer(), shift, lift);
  const std::vector<Contact>& contacts = set.measure();
  EXPECT_EQ(set.remeasured(), static_cast<int>(set.held().size()));
  EXPECT_EQ(set.carried(), 0);  // no normal turned
  auto far = layer(10.0);
  move(*far, shift, lift);
  std::map<PairKey, Contact> seen;
  for (const Contact& c : far->detect()) seen[key_of(c)] = c;
  int between_surfaces = 0;
  for (const Contact& c : contacts) {
    ASSERT_TRUE(seen.count(key_of(c)));
    const Contact& f = seen[key_of(c)];
    EXPECT_NEAR(c.gap_um, f.gap_um, 1e-12);
    EXPECT_LT((c.normal - f.normal).norm(), 1e-12);
    EXPECT_LT((c.a.point_um - f.a.point_um).norm(), 1e-12);
    EXPECT_LT((c.b.point_um - f.b.point_um).norm(), 1e-12);
    EXPECT_GT(c.gap_um, kAlarm);
    between_surfaces += c.between_surfaces();
  }
  EXPECT_GT(between_surfaces, 0);
}

// The pairs with the filopodium that `set` holds, by pair.
std::map<PairKey, Contact> held_with_filopodium(const ContactSet& set) {
  std::map<PairKey, Contact> held;
  for (const Contact& c : set.held()) {
    if (c.with_filopodium()) held[key_of(c)] = c;
  }
  return held;
}

// `c` is the held record `h` carried: the same normal, its points moved with their sides by
// motion_a and motion_b, its gap measured along the normal.
void expect_carried(const Contact& c, const Contact& h, const Vec3& motion_a,
                    const Vec3& motion_b) {
  EXPECT_LT((c.normal - h.normal).norm(), 1e-15);
  EXPECT_LT((c.a.point_um - h.a.point_um - motion_a).norm(), 1e-12);
  EXPECT_LT((c.b.point_um - h.b.point_um - motion_b).norm(), 1e-12);
  EXPECT_NEAR(c.gap_um, h.gap_um + h.normal.dot(motion_b - motion_a), 1e-12);
}

// A filopodium always carried (a lightened one): every held pair of it keeps its start's normal
// and weights, its points moved with its sides and its gap measured along that normal, found
// again or not and reported once; the pairs of two surfaces are measured again as before.
TEST_F(HeldPairs, AnAlwaysCarriedFilopodiumKeepsEveryPairsStartLinearisation) {
  ContactSet set(layer(kAlarm));
  EXPECT_FALSE(set.carries_all_pairs_of(2));
  set.carry_all_pairs_of(2);
  EXPECT_TRUE(set.carries_all_pairs_of(2));
  EXPECT_FALSE(set.carries_all_pairs_of(1));
  EXPECT_THROW(set.carry_all_pairs_of(3), std::out_of_range);
  set.hold();
  std::map<PairKey, Contact> held = held_with_filopodium(set);
  const int with_filopodium = static_cast<int>(held.size());
  ASSERT_GT(with_filopodium, 3);
  for (const Vec3& lift : {Vec3(0.01, 0.03, 0.45), Vec3(0.002, 0.001, 0.003)}) {  // away, close
    const Vec3 shift(0.5, 0.02, -0.01);
    move(set.layer(), shift, lift);
    const auto motion = [&](const ContactSide& s) {
      return s.component == 1 ? shift : s.component == 2 ? lift : Vec3::Zero();
    };
    const std::vector<Contact>& contacts = set.measure();
    EXPECT_EQ(set.carried(), with_filopodium);
    std::map<PairKey, int> count;
    int carried = 0;
    for (const Contact& c : contacts) {
      ++count[key_of(c)];
      if (!held.count(key_of(c))) continue;
      const Contact& h = held[key_of(c)];
      expect_carried(c, h, motion(h.a), motion(h.b));
      ++carried;
    }
    EXPECT_EQ(carried, with_filopodium);
    for (const auto& [key, n] : count) EXPECT_EQ(n, 1);
  }
}

// Detection told to leave a component out gives the others' contacts as before, in the same
// order, and none of its own (what the contact set asks for its always carried filopodia).
TEST_F(HeldPairs, DetectionLeavesOutTheComponentsItIsToldTo) {
  auto l = layer(kAlarm);
  const std::vector<Contact> all = l->detect();
  std::vector<Contact> others;
  for (const Contact& c : all) {
    if (c.a.component != 2 && c.b.component != 2) others.push_back(c);
  }
  ASSERT_GT(all.size(), others.size());
  ASSERT_FALSE(others.empty());
  const std::vector<char> without = {0, 0, 1};
  const std::vector<Contact>& left = l->detect(without);
  ASSERT_EQ(left.size(), others.size());
  for (std::size_t i = 0; i < left.size(); ++i) {
    EXPECT_EQ(left[i].primitives(), others[i].primitives());
    EXPECT_EQ(left[i].gap_um, others[i].gap_um);
  }
  EXPECT_EQ(l->detect(std::vector<char>{0}).size(), all.size());  // ids past its end: kept
}

// What detection finds with an always carried filopodium at the free positions is not a
// contact: its free motion, its root not held, says nothing of where it can go. Slid 0.8 µm
// along its axis and lowered onto the tops, it meets triangles it was not near at the start;
// only its held pairs are its contacts, each once. Without carrying, those new pairs are rows.
TEST_F(HeldPairs, AnAlwaysCarriedFilopodiumHasNoPairsButItsHeldOnes) {
  const Vec3 shift(0.02, 0.0, 0.0), slide(0.8, 0.0, -0.05);
  const auto chain_pairs = [](const std::vector<Contact>& contacts) {
    std::map<PairKey, int> count;
    for (const Contact& c : contacts) {
      if (c.with_filopodium()) ++count[key_of(c)];
    }
    return count;
  };
  ContactSet plain(layer(kAlarm));
  plain.hold();
  const std::map<PairKey, Contact> held = held_with_filopodium(plain);
  move(plain.layer(), shift, slide);
  int fresh = 0;
  for (const auto& [key, n] : chain_pairs(plain.measure())) fresh += held.count(key) ? 0 : 1;
  EXPECT_GT(fresh, 3);  // the slide brings new pairs into range

  ContactSet carried(layer(kAlarm));
  carried.carry_all_pairs_of(2);
  carried.hold();
  move(carried.layer(), shift, slide);
  const std::map<PairKey, int> count = chain_pairs(carried.measure());
  EXPECT_EQ(count.size(), held.size());
  for (const auto& [key, n] : count) {
    EXPECT_EQ(held.count(key), 1u);
    EXPECT_EQ(n, 1);
  }
}

// The filopodium lies across the two bodies' tops; its free motion carries it 1.5 µm down,
// through both. Measured afresh there, some of its pairs push it on down, out through the
// bottom; those keep their start's linearisation and push it back up the way it came, by
// exactly the depth it was carried, and every pair is reported once.
TEST_F(HeldPairs, AFilopodiumCarriedThroughABodyIsNotPushedOnThroughIt) {
  ContactSet set(layer(kAlarm));
  set.hold();
  std::map<PairKey, Contact> held = held_with_filopodium(set);
  ASSERT_GT(held.size(), 3u);
  const Vec3 down(0, 0, -1.5);
  move(set.layer(), Vec3::Zero(), down);
  std::vector<Contact> pairs;
  for (const auto& [key, c] : held) pairs.push_back(c);
  std::vector<Contact> afresh;
  set.layer().measure(pairs, afresh);
  std::map<PairKey, bool> turned;
  int turned_count = 0;
  for (std::size_t k = 0; k < afresh.size(); ++k) {
    turned[key_of(afresh[k])] = afresh[k].normal.dot(pairs[k].normal) < 0;
    turned_count += turned[key_of(afresh[k])];
  }
  ASSERT_GT(turned_count, 0);  // the case this guards against does arise here

  const std::vector<Contact>& contacts = set.measure();
  EXPECT_EQ(set.carried(), turned_count);
  std::map<PairKey, int> count;
  for (const Contact& c : contacts) {
    ++count[key_of(c)];
    if (!held.count(key_of(c))) continue;
    const Contact& h = held[key_of(c)];
    EXPECT_GE(c.normal.dot(h.normal), 0);
    if (!turned[key_of(c)]) continue;
    expect_carried(c, h, h.a.component == 2 ? down : Vec3::Zero(),
                   h.b.component == 2 ? down : Vec3::Zero());
  }
  for (const auto& [key, n] : count) EXPECT_EQ(n, 1);
}

// The gap of a held pair with a filopodium, measured at slightly moved positions, changes to
// first order by the row's own linearisation n·(Σ w_b Δx_b − Σ w_a Δx_a): the error falls with
// the square of the motion. (Between two surfaces the facing points slide over tilted faces, a
// first-order change the rows leave to the next step's measurement.)
TEST_F(HeldPairs, GapAtMovedPositionsMatchesTheRowLinearisation) {
  RandomStream r = RandomStream(17).child("held");
  const auto random_motion = [&r](Eigen::Index nodes) {
    Mat3X d(3, nodes);
    for (Eigen::Index i = 0; i < nodes; ++i) d.col(i) = r.unit_vector();
    return d;
  };
  const std::array<Mat3X, 3> motion = {random_motion(a.positions.cols()),
                                       random_motion(b.positions.cols()),
                                       random_motion(chain.cols())};
  ContactSet set(layer(kAlarm));
  set.hold();
  const std::vector<Contact> start = set.measure();
  ASSERT_FALSE(start.empty());
  std::vector<Contact> with_filopodium;
  for (const Contact& c : start) {
    if (!c.between_surfaces()) with_filopodium.push_back(c);
  }
  ASSERT_GT(with_filopodium.size(), 3u);
  // n·(Σ w_b Δx_b − Σ w_a Δx_a) for motions eps × motion.
  const auto side_motion = [&](const ContactSide& s, double eps) {
    Vec3 m = Vec3::Zero();
    for (int i = 0; i < s.node_count; ++i) {
      m += s.weights[i] * eps *
           motion[static_cast<std::size_t>(s.component)].col(s.nodes[static_cast<std::size_t>(i)]);
    }
    return m;
  };
  std::vector<double> worst;
  int compared = 0;
  for (double eps : {1e-4, 1e-5}) {
    ProximityLayer& l = set.layer();
    l.set_positions(0, a.positions + eps * motion[0]);
    l.set_positions(1, b.positions + eps * motion[1]);
    l.set_positions(2, chain + eps * motion[2]);
    std::vector<Contact> moved;
    l.measure(with_filopodium, moved);
    ASSERT_EQ(moved.size(), with_filopodium.size());
    double w = 0.0;
    for (std::size_t k = 0; k < moved.size(); ++k) {
      const Contact& s = with_filopodium[k];
      const double predicted =
          s.gap_um + s.normal.dot(side_motion(s.b, eps) - side_motion(s.a, eps));
      w = std::max(w, std::abs(moved[k].gap_um - predicted));
      ++compared;
    }
    worst.push_back(w);
  }
  const double ratio = worst[0] / std::max(worst[1], 1e-300);
  std::printf(
      "held gaps against the rows' linearisation: %d pairs, error %.3g at 1e-4 um, "
      "%.3g at 1e-5 um (ratio %.1f)\n",
      compared / 2, worst[0], worst[1], ratio);
  EXPECT_LT(worst[0], 1e-6);
  EXPECT_GT(ratio, 30.0);  // second order: 100 for an exactly quadratic error
}

// A held pair that detection at the new positions reports again appears once.
TEST_F(HeldPairs, APairFoundAgainIsNotDoubled) {
  ContactSet set(layer(kAlarm));
  set.hold();
  move(set.layer(), Vec3(0.01, 0, 0), Vec3::Zero());
  const std::vector<Contact>& contacts = set.measure();
  EXPECT_LT(set.remeasured(), static_cast<int>(set.held().size()) / 2);
  std::map<PairKey, int> count;
  for (const Contact& c : contacts) ++count[key_of(c)];
  for (const auto& [key, n] : count) EXPECT_EQ(n, 1);
}

}  // namespace
}  // namespace filosim
