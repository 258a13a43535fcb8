// The layer against the brute-force oracle over ALL primitive pairs, on random configurations of
// a body pair, a body and a filopodium, and two filopodia: every pair the oracle puts within the
// alarm distance is found and nothing else, gaps agree to 1e-9 µm (exact routines) or 1e-6 µm
// (GJK), normals to 1e-6 (two body surfaces: their own rule, along the bisector). The
// configurations are separated by a plane, so no surface is inside another and the oracle's
// unsigned distances are the signed gaps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "collision/proximity_layer.h"
#include "common/random.h"
#include "oracle.h"
#include "test_shapes.h"

namespace filosim {
namespace {

constexpr double kAlarm = 0.3;
constexpr double kRadius = 0.15;

CollisionClasses all_classes() { return {true, true, true, true, true}; }

using PairKey = std::tuple<int, int, int, int>;  // component a, primitive a, component b, prim b

struct Expected {
  double gap = 0.0;
  double core_distance = 0.0;
  Vec3 normal = Vec3::Zero();
};

oracle::Triangle triangle(const test::TestBody& b, int t) {
  return {b.positions.col(b.surface.triangles(0, t)), b.positions.col(b.surface.triangles(1, t)),
          b.positions.col(b.surface.triangles(2, t))};
}

struct Agreement {
  int compared = 0;
  double worst_gap = 0.0;     ///< largest |gap − oracle gap| [µm]
  double worst_normal = 0.0;  ///< largest |n − oracle n|
  void report(const char* what) const {
    std::printf("%s: %d pairs, worst gap error %.3g um, worst normal error %.3g\n", what, compared,
                worst_gap, worst_normal);
  }
};

// Compares the layer's contacts with the oracle's pairs.
void compare(Agreement& agreement, const std::vector<Contact>& contacts,
             const std::map<PairKey, Expected>& expected, double gap_tolerance) {
  std::map<PairKey, const Contact*> found;
  for (const Contact& c : contacts) {
    found[{c.a.component, c.a.primitive, c.b.component, c.b.primitive}] = &c;
    EXPECT_LT(c.gap_um, kAlarm);
  }
  for (const auto& [key, e] : expected) {
    const auto it = found.find(key);
    if (it == found.end()) {
      ADD_FAILURE() << "oracle pair (" << std::get<0>(key) << ":" << std::get<1>(key) << ", "
                    << std::get<2>(key) << ":" << std::get<3>(key) << ") at gap " << e.gap
                    << " not found";
      continue;
    }
    const Contact& c = *it->second;
    EXPECT_NEAR(c.gap_um, e.gap, gap_tolerance);
    agreement.worst_gap = std::max(agreement.worst_gap, std::abs(c.gap_um - e.gap));
    if (e.core_distance > 1e-6) {
      EXPECT_LT((c.normal - e.normal).norm(), 1e-6)
          << c.normal.transpose() << " vs " << e.normal.transpose();
      agreement.worst_normal = std::max(agreement.worst_normal, (c.normal - e.normal).norm());
    }
    EXPECT_NEAR(c.gap_um, c.normal.dot(c.b.point_um - c.a.point_um) - c.a.radius_um - c.b.radius_um,
                1e-12);
    ++agreement.compared;
    found.erase(it);
  }
  for (const auto& [key, c] : found) {
    // Only a pair within rounding of the alarm distance may be found without the oracle's.
    EXPECT_GT(c->gap_um, kAlarm - 1e-6) << "extra contact at gap " << c->gap_um;
  }
}

void add_expected(std::map<PairKey, Expected>& out, PairKey key, const oracle::Closest& o,
                  double radii) {
  const double gap = o.distance - radii;
  if (!(gap < kAlarm - 1e-6)) return;
  out[key] = {gap, o.distance, (o.q - o.p).normalized()};
}

// A random walk of `segments` steps of segment_um from `start`, turning by up to max_turn rad
// per step; `lift(i)` adds a height along `up` to node i (zero for a free 3D walk).
template <class Lift>
Mat3X random_walk(RandomStream& r, const Vec3& start, Vec3 direction, int segments,
                  double segment_um, double max_turn, const Vec3& up, const Lift& lift) {
  Mat3X x(3, segments + 1);
  Vec3 p = start;
  for (int i = 0; i <= segments; ++i) {
    x.col(i) = p + lift(i) * up;
    const Vec3 axis = direction.cross(r.unit_vector()).normalized();
    direction = Eigen::AngleAxisd(r.uniform(-max_turn, max_turn), axis) * direction;
    if (up.squaredNorm() > 0) direction = (direction - direction.dot(up) * up).normalized();
    p += segment_um * direction;
  }
  return x;
}

Vec3 outward(const oracle::Triangle& t) { return (t[1] - t[0]).cross(t[2] - t[0]).normalized(); }

// Two body surfaces follow their own rule (contact.h): along the bisector of the outward
// normals, the gap between the facing points, which the oracle finds by clipping the triangles'
// projections; pairs within the alarm distance that do not face each other are no contact.
TEST(RandomPairs, BodyPairMatchesOracle) {
  RandomStream r = RandomStream(601).child("body-pair");
  Agreement agreement;
  int not_facing = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const auto radii = [&] { return Vec3(r.uniform(2, 4), r.uniform(2, 4), r.uniform(2, 4)); };
    const test::TestBody a =
        test::ellipsoid_body(2, radii(), Vec3::Zero(), test::random_rotation(r));
    test::TestBody b = test::ellipsoid_body(2, radii(), Vec3::Zero(), test::random_rotation(r));
    const Vec3 u = r.unit_vector();
    const double shift =
        test::support(a.positions, u) + test::support(b.positions, -u) + r.uniform(0.0, 0.25);
    b.positions.colwise() += shift * u;
    ProximityLayer layer({kAlarm, all_classes()});
    const int ia = layer.add_body(1, a.surface, a.positions);
    const int ib = layer.add_body(2, b.surface, b.positions);
    std::map<PairKey, Expected> expected;
    std::map<PairKey, bool> borderline;  // within rounding of the alarm, or of facing
    for (int ta = 0; ta < a.surface.triangles.cols(); ++ta) {
      for (int tb = 0; tb < b.surface.triangles.cols(); ++tb) {
        const oracle::Triangle xa = triangle(a, ta), xb = triangle(b, tb);
        const double distance = oracle::triangle_triangle(xa, xb).distance;
        if (!(distance < kAlarm + 1e-6)) continue;
        const PairKey key{ia, ta, ib, tb};
        const Vec3 n = (outward(xa) - outward(xb)).normalized();
        const oracle::AlongDirection along = oracle::gap_along(xa, xb, n);
        if (distance > kAlarm - 1e-6) {
          borderline[key] = true;
        } else if (along.found) {
          expected[key] = {along.gap, 1.0, n};
        } else {
          borderline[key] = true;  // no overlap, or one too thin for the clipping to see
          ++not_facing;
        }
      }
    }
    std::map<PairKey, const Contact*> found;
    for (const Contact& c : layer.detect()) {
      found[{c.a.component, c.a.primitive, c.b.component, c.b.primitive}] = &c;
    }
    for (const auto& [key, e] : expected) {
      const auto it = found.find(key);
      if (it == found.end()) {
        ADD_FAILURE() << "oracle pair (" << std::get<1>(key) << ", " << std::get<3>(key)
                      << ") facing at gap " << e.gap << " not found";
        continue;
      }
      const Contact& c = *it->second;
      EXPECT_NEAR(c.gap_um, e.gap, 1e-9);
      EXPECT_LT((c.normal - e.normal).norm(), 1e-12);
      EXPECT_NEAR(c.gap_um, c.normal.dot(c.b.point_um - c.a.point_um), 1e-12);
      // The facing points lie on one line along n.
      EXPECT_LT((c.b.point_um - c.a.point_um - c.gap_um * c.normal).norm(), 1e-9);
      agreement.worst_gap = std::max(agreement.worst_gap, std::abs(c.gap_um - e.gap));
      agreement.worst_normal = std::max(agreement.worst_normal, (c.normal - e.normal).norm());
      ++agreement.compared;
      found.erase(it);
    }
    for (const auto& [key, c] : found) {
      EXPECT_TRUE(borderline.count(key)) << "extra contact (" << std::get<1>(key) << ", "
                                         << std::get<3>(key) << ") at gap " << c->gap_um;
    }
    EXPECT_EQ(layer.stats().last.epa_calls, 0);
  }
  agreement.report("body pair (exact)");
  std::printf("body pair: %d pairs within the alarm distance that do not face\n", not_facing);
  EXPECT_GT(agreement.compared, 100);
}

TEST(RandomPairs, BodyAndFilopodiumMatchOracle) {
  RandomStream r = RandomStream(602).child("body-filopodium");
  Agreement agreement;
  for (int trial = 0; trial < 10; ++trial) {
    const Vec3 radii(r.uniform(2, 4), r.uniform(2, 4), r.uniform(2, 4));
    const test::TestBody body =
        test::ellipsoid_body(2, radii, Vec3::Zero(), test::random_rotation(r));
    const Vec3 u = r.unit_vector();
    const double h = test::support(body.positions, u);
    const Vec3 tangent = u.unitOrthogonal();
    // The axis stays beyond the supporting plane (outside the body); the capsule may dip into
    // the surface by up to its radius.
    const Mat3X chain = random_walk(r, h * u - 1.5 * tangent, tangent, 14, 0.25, 0.5, u,
                                    [&](int) { return r.uniform(0.0, kAlarm); });
    ProximityLayer layer({kAlarm, all_classes()});
    const int ib = layer.add_body(1, body.surface, body.positions);
    const int ic = layer.add_chain(2, kRadius, chain);
    std::map<PairKey, Expected> expected;
    for (int t = 0; t < body.surface.triangles.cols(); ++t) {
      for (int s = 0; s + 1 < chain.cols(); ++s) {
        // Side a is the body (the lower id): the oracle runs triangle first.
        auto o = oracle::segment_triangle(chain.col(s), chain.col(s + 1), triangle(body, t));
        std::swap(o.p, o.q);
        add_expected(expected, {ib, t, ic, s}, o, kRadius);
      }
    }
    std::vector<Contact> between;
    for (const Contact& c : layer.detect()) {
      if (c.pair_class == PairClass::body_filopodium) between.push_back(c);
    }
    compare(agreement, between, expected, 1e-6);
  }
  agreement.report("body-filopodium (GJK)");
  EXPECT_GT(agreement.compared, 50);
}

TEST(RandomPairs, TwoFilopodiaMatchOracle) {
  RandomStream r = RandomStream(603).child("filopodia");
  Agreement agreement;
  for (int trial = 0; trial < 20; ++trial) {
    const auto flat = [](int) { return 0.0; };
    const Mat3X a =
        random_walk(r, Vec3::Zero(), r.unit_vector(), 12, 0.25, 0.6, Vec3::Zero(), flat);
    const Vec3 start = a.col(r.uniform_int(0, 12)) + r.uniform(0.2, 0.7) * r.unit_vector();
    const Mat3X b = random_walk(r, start, r.unit_vector(), 12, 0.25, 0.6, Vec3::Zero(), flat);
    ProximityLayer layer({kAlarm, all_classes()});
    const int ia = layer.add_chain(1, kRadius, a);
    const int ib = layer.add_chain(2, 0.1, b);
    std::map<PairKey, Expected> expected;
    for (int s = 0; s < 12; ++s) {
      for (int t = 0; t < 12; ++t) {
        add_expected(expected, {ia, s, ib, t},
                     oracle::segment_segment(a.col(s), a.col(s + 1), b.col(t), b.col(t + 1)),
                     kRadius + 0.1);
      }
    }
    std::vector<Contact> between;
    for (const Contact& c : layer.detect()) {
      if (c.pair_class == PairClass::filopodium_filopodium) between.push_back(c);
    }
    compare(agreement, between, expected, 1e-9);
  }
  agreement.report("two filopodia (exact)");
  EXPECT_GT(agreement.compared, 50);
}

}  // namespace
}  // namespace filosim
