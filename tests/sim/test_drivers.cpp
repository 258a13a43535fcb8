#include <gtest/gtest.h>

#include <cmath>

#include "sim/tip_force_schedule.h"
#include "sim/trajectory.h"

namespace filosim {
namespace {

TEST(Trajectory, LinearFromTheStartThroughWaypointsThenStays) {
  const Trajectory t(Vec3(0, 0, 0), {{10, Vec3(1, 0, 0)}, {20, Vec3(1, 2, 0)}});
  EXPECT_EQ(t.at_frame(0), Vec3(0, 0, 0));
  EXPECT_TRUE(t.at_frame(5).isApprox(Vec3(0.5, 0, 0)));
  EXPECT_EQ(t.at_frame(10), Vec3(1, 0, 0));
  EXPECT_TRUE(t.at_frame(15).isApprox(Vec3(1, 1, 0)));
  EXPECT_EQ(t.at_frame(70), Vec3(1, 2, 0));
}

TEST(Trajectory, AFrameZeroWaypointIsTheStart) {
  const Trajectory t(Vec3(1, 1, 1), {{0, Vec3(1, 1, 1)}, {4, Vec3(3, 1, 1)}});
  EXPECT_TRUE(t.at_frame(2).isApprox(Vec3(2, 1, 1)));
}

FilopodiumGeometry straight_filopodium(TipDirection d) {
  FilopodiumGeometry f;
  f.rest_positions.resize(3, 3);
  f.rest_positions << 0, 0, 0, 0, 0, 0, 0, 1, 2;  // along z
  f.tip_force.present = true;
  f.tip_force.direction = d;
  f.tip_force_pn = 150.0;
  return f;
}

TEST(TipForceSchedule, LateralIsPerpendicularTangentIsAlongTheTip) {
  const RandomStream r = RandomStream(1).child("tip");
  const TipForceSchedule lateral(straight_filopodium(TipDirection::lateral), 10, r);
  const Vec3 f = lateral.force_during_frame(3);
  EXPECT_NEAR(f.norm(), 150.0, 1e-9);
  EXPECT_NEAR(f.z(), 0.0, 1e-9);
  const TipForceSchedule tangent(straight_filopodium(TipDirection::tangent), 10, r);
  EXPECT_TRUE(tangent.force_during_frame(0).isApprox(Vec3(0, 0, 150)));
}

TEST(TipForceSchedule, APeriodDrawsNewDirectionsAtItsFrames) {
  FilopodiumGeometry f = straight_filopodium(TipDirection::random);
  f.tip_force.periodic = true;
  f.tip_force.period_frames = {5, 5};
  const TipForceSchedule s(f, 20, RandomStream(2).child("tip"));
  EXPECT_EQ(s.force_during_frame(0), s.force_during_frame(4));
  EXPECT_NE(s.force_during_frame(4), s.force_during_frame(5));
  EXPECT_EQ(s.force_during_frame(5), s.force_during_frame(9));
  EXPECT_NE(s.force_during_frame(9), s.force_during_frame(10));
  EXPECT_NEAR(s.force_during_frame(12).norm(), 150.0, 1e-9);
  // The same stream gives the same schedule.
  const TipForceSchedule again(f, 20, RandomStream(2).child("tip"));
  EXPECT_EQ(s.force_during_frame(17), again.force_during_frame(17));
}

TEST(TipForceSchedule, LateralAzimuthsAreUniform) {
  // The mean of many lateral unit directions vanishes.
  Vec3 sum = Vec3::Zero();
  for (int i = 0; i < 4000; ++i) {
    const TipForceSchedule s(straight_filopodium(TipDirection::lateral), 1,
                             RandomStream(3).child("tip", static_cast<std::uint64_t>(i)));
    sum += s.force_during_frame(0) / 150.0;
  }
  EXPECT_LT(sum.norm() / 4000, 0.05);
}

}  // namespace
}  // namespace filosim
