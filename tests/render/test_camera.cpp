// The camera model of docs/scene-format.md on flat signals: mean and variance of 10⁶ voxels against
// the model's formulas for each noise term alone and all together, clipping, bit depths, and
// reproducibility (seed, frame, threads).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <tbb/global_control.h>

#include "common/error.h"
#include "render/camera.h"

namespace filosim {
namespace {

const Vec3i kMillion(100, 100, 100);

struct Moments {
  double mean = 0.0;
  double variance = 0.0;
};

Moments moments_of(const VolumeU16& v) {
  double sum = 0.0;
  for (std::uint16_t x : v.values()) sum += x;
  const double mean = sum / static_cast<double>(v.size());
  double spread = 0.0;
  for (std::uint16_t x : v.values()) spread += (x - mean) * (x - mean);
  return {mean, spread / static_cast<double>(v.size())};
}

CameraSpec test_camera() {
  CameraSpec c;
  c.photons_per_particle = 2.0;
  c.quantum_efficiency = 0.8;
  c.background = 2.0;
  c.dark_current = 3.0;  // large enough that 10⁶ voxels resolve its variance to ~0.2 %
  c.readout_noise = 1.5;
  c.gain = 1.0;
  c.offset = 100.0;
  c.bit_depth = 16;
  return c;
}

// docs/scene-format.md: mean = offset + gain (QE photons + dark), variance = gain² (QE photons
// [shot] + dark [dark] + readout² [readout]) + 1/12 when the value before rounding is
// continuous (read-out noise on, or a non-integer gain with noise present).
Moments model(const CameraSpec& c, const OpticsEffects& e, double signal) {
  const double photons = c.photons_per_particle * signal + (e.background ? c.background : 0.0);
  const double dark = e.dark_current ? c.dark_current : 0.0;
  const double mean = c.offset + c.gain * (c.quantum_efficiency * photons + dark);
  double variance = c.gain * c.gain *
                    ((e.shot_noise ? c.quantum_efficiency * photons : 0.0) + dark +
                     (e.readout_noise ? c.readout_noise * c.readout_noise : 0.0));
  const bool noisy = e.shot_noise || e.dark_current || e.readout_noise;
  if (e.readout_noise || (noisy && c.gain != std::round(c.gain))) variance += 1.0 / 12.0;
  return {mean, variance};
}

VolumeU16 expose_flat(const CameraSpec& c, const OpticsEffects& e, double signal,
                      std::uint64_t seed = 1, std::uint64_t frame = 0) {
  const Camera camera(c, e, RandomStream(seed).child("camera"));
  return camera.expose(Volume(kMillion, Vec3::Ones(), Vec3::Zero(), static_cast<float>(signal)),
                       frame);
}

void expect_matches_model(const CameraSpec& c, const OpticsEffects& e, double signal) {
  const Moments got = moments_of(expose_flat(c, e, signal));
  const Moments want = model(c, e, signal);
  // The signal part of the mean (above the offset) and the variance, each within 1 %.
  EXPECT_NEAR(got.mean - c.offset, want.mean - c.offset, 0.01 * (want.mean - c.offset));
  EXPECT_NEAR(got.variance, want.variance, 0.01 * want.variance);
}

TEST(Camera, NoNoiseIsTheRoundedExpectation) {
  CameraSpec c = test_camera();
  c.gain = 1.7;
  for (bool background : {false, true}) {
    OpticsEffects e;
    e.background = background;
    const VolumeU16 grey = expose_flat(c, e, 20.0);
    const double expected = std::floor(model(c, e, 20.0).mean + 0.5);
    EXPECT_TRUE(std::all_of(grey.values().begin(), grey.values().end(),
                            [&](std::uint16_t x) { return x == expected; }))
        << "background " << background;
  }
}

TEST(Camera, ShotNoiseAloneIsPoissonOfTheExpectedCount) {
  OpticsEffects e;
  e.shot_noise = true;
  expect_matches_model(test_camera(), e, 20.0);  // mean 32: the PTRS branch
  expect_matches_model(test_camera(), e, 3.0);   // mean 4.8: multiplication branch
  expect_matches_model(test_camera(), e, 400.0);
}

TEST(Camera, BackgroundWithShotNoise) {
  OpticsEffects e;
  e.shot_noise = true;
  e.background = true;
  expect_matches_model(test_camera(), e, 0.0);  // a background voxel
  expect_matches_model(test_camera(), e, 20.0);
}

TEST(Camera, DarkCurrentAlone) {
  OpticsEffects e;
  e.dark_current = true;
  expect_matches_model(test_camera(), e, 20.0);
}

TEST(Camera, ReadoutNoiseAloneWithTheRoundingTerm) {
  OpticsEffects e;
  e.readout_noise = true;
  CameraSpec c = test_camera();
  expect_matches_model(c, e, 20.0);
  // Small read-out noise: the rounding term is 19 % of the variance here.
  c.readout_noise = 0.6;
  expect_matches_model(c, e, 20.0);
}

TEST(Camera, AllNoiseTogether) {
  OpticsEffects e;
  e.background = e.shot_noise = e.dark_current = e.readout_noise = true;
  CameraSpec c = test_camera();
  expect_matches_model(c, e, 20.0);
  c.gain = 2.3;
  expect_matches_model(c, e, 20.0);
  expect_matches_model(CameraSpec{}, e, 5.0);  // the scene defaults
}

TEST(Camera, ClipsToTheBitDepth) {
  OpticsEffects e;
  e.shot_noise = true;
  CameraSpec c = test_camera();
  for (int bits : {8, 12, 16}) {
    c.bit_depth = bits;
    const Camera camera(c, e, RandomStream(3).child("camera"));
    EXPECT_EQ(camera.max_grey(), (1 << bits) - 1);
    const VolumeU16 grey =
        camera.expose(Volume(Vec3i(50, 50, 4), Vec3::Ones(), Vec3::Zero(), 1e5f), 0);
    EXPECT_TRUE(std::all_of(grey.values().begin(), grey.values().end(),
                            [&](std::uint16_t x) { return x == (1 << bits) - 1; }))
        << bits << " bits";
  }
  // 8-bit frames are stored as uint8.
  c.bit_depth = 8;
  c.offset = 154.0;
  const Camera camera(c, e, RandomStream(3).child("camera"));
  const VolumeU16 grey =
      camera.expose(Volume(Vec3i(50, 50, 4), Vec3::Ones(), Vec3::Zero(), 60.0f), 0);
  const VolumeU8 narrow = narrow_to_u8(grey);
  std::uint16_t lo = 255, hi = 0;
  for (std::size_t n = 0; n < grey.size(); ++n) {
    EXPECT_EQ(narrow[n], grey[n]);
    lo = std::min(lo, grey[n]);
    hi = std::max(hi, grey[n]);
  }
  EXPECT_LT(lo, 255);  // mean 250, sd 10: unclipped values survive
  EXPECT_EQ(hi, 255);  // and the top tail is clipped
  VolumeU16 too_bright(Vec3i(1, 1, 1), Vec3::Ones(), Vec3::Zero(), 256);
  EXPECT_THROW(narrow_to_u8(too_bright), std::invalid_argument);
}

TEST(Camera, ClipsAtZeroInsteadOfWrapping) {
  OpticsEffects e;
  e.readout_noise = true;
  CameraSpec c = test_camera();
  c.offset = 0.0;
  const VolumeU16 grey = expose_flat(c, e, 0.0);
  const auto [lo, hi] = std::minmax_element(grey.values().begin(), grey.values().end());
  EXPECT_EQ(*lo, 0);
  EXPECT_LT(*hi, 20);  // no negative value wrapped round to 65535
  // Half the voxels round to <= 0: P(N(0, 1.5²) < 0.5) = 0.63.
  const double zeros = std::count(grey.values().begin(), grey.values().end(), 0) / 1e6;
  EXPECT_NEAR(zeros, 0.6306, 0.003);
}

TEST(Camera, SameSeedSameFrameIdentical) {
  OpticsEffects e;
  e.background = e.shot_noise = e.dark_current = e.readout_noise = true;
  const VolumeU16 a = expose_flat(test_camera(), e, 20.0, 1, 4);
  const VolumeU16 b = expose_flat(test_camera(), e, 20.0, 1, 4);
  const VolumeU16 other_frame = expose_flat(test_camera(), e, 20.0, 1, 5);
  const VolumeU16 other_seed = expose_flat(test_camera(), e, 20.0, 2, 4);
  const std::size_t bytes = a.size() * sizeof(std::uint16_t);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), bytes), 0);
  EXPECT_NE(std::memcmp(a.data(), other_frame.data(), bytes), 0);
  EXPECT_NE(std::memcmp(a.data(), other_seed.data(), bytes), 0);
}

TEST(Camera, ByteIdenticalForOneAndTwoThreads) {
  OpticsEffects e;
  e.background = e.shot_noise = e.dark_current = e.readout_noise = true;
  VolumeU16 one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = expose_flat(test_camera(), e, 20.0);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = expose_flat(test_camera(), e, 20.0);
  }
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(std::uint16_t)), 0);
}

TEST(Camera, RejectsBadSettingsAndSignals) {
  CameraSpec c;
  c.bit_depth = 10;
  EXPECT_THROW(Camera(c, OpticsEffects{}, RandomStream(1)), InputError);
  c = CameraSpec{};
  c.quantum_efficiency = 1.5;
  EXPECT_THROW(Camera(c, OpticsEffects{}, RandomStream(1)), InputError);
  c = CameraSpec{};
  c.gain = 0.0;
  EXPECT_THROW(Camera(c, OpticsEffects{}, RandomStream(1)), InputError);
  const Camera camera(CameraSpec{}, OpticsEffects{}, RandomStream(1));
  Volume bad(Vec3i(2, 2, 2));
  bad[3] = std::nanf("");
  EXPECT_THROW(camera.expose(bad, 0), NumericalError);
}

}  // namespace
}  // namespace filosim
