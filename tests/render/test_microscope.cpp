// The per-frame driver: only the stages the effects call for, the signal chain on flat
// phantoms, and reproducibility of whole frames (seed, threads).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <tbb/global_control.h>

#include "common/error.h"
#include "render/microscope.h"
#include "render/separable_kernel.h"

namespace filosim {
namespace {

MicroscopeSpec small_microscope() {
  MicroscopeSpec m;
  m.has_voxel_size = true;
  m.voxel_size_um = Vec3(0.126, 0.126, 1.0);
  m.size = Vec3i(40, 32, 6);
  m.oversampling = Vec3i(2, 2, 4);
  return m;
}

std::vector<std::string> stage_names(const Microscope& m) {
  std::vector<std::string> names;
  for (const auto& [name, timing] : m.stage_timings()) names.push_back(name);
  return names;
}

TEST(Microscope, BuildsOnlyTheStagesTheEffectsCallFor) {
  const MicroscopeSpec spec = small_microscope();
  OpticsEffects none;
  const Microscope bare(spec, none, Vec3::Zero(), RandomStream(1));
  EXPECT_EQ(bare.psf(), nullptr);
  EXPECT_EQ(bare.convolver(), nullptr);
  EXPECT_EQ(stage_names(bare),
            (std::vector<std::string>{"optics.camera", "optics.camera.integration"}));
  OpticsEffects optics;
  optics.blur = optics.illumination = true;
  const Microscope full(spec, optics, Vec3::Zero(), RandomStream(1));
  ASSERT_NE(full.psf(), nullptr);
  EXPECT_NEAR(volume_sum(*full.psf()), 1.0, 1e-5);
  EXPECT_TRUE(full.psf()->voxel_size_um().isApprox(Vec3(0.063, 0.063, 0.25)));
  EXPECT_EQ(stage_names(full),
            (std::vector<std::string>{"optics.blur", "optics.illumination", "optics.camera",
                                      "optics.camera.integration"}));
}

TEST(Microscope, PhantomGridAndFlatSignal) {
  MicroscopeSpec spec = small_microscope();
  spec.camera.gain = 1.0;
  const Microscope probe(spec, OpticsEffects{}, Vec3(1, 2, 3), RandomStream(1));
  const Volume grid = probe.make_phantom();
  EXPECT_EQ(grid.dims(), Vec3i(80, 64, 24));
  EXPECT_EQ(grid.origin_um(), Vec3(1, 2, 3));
  EXPECT_TRUE(grid.voxel_size_um().isApprox(Vec3(0.063, 0.063, 0.25)));

  Microscope m(spec, OpticsEffects{}, Vec3(1, 2, 3), RandomStream(1));
  Volume phantom = m.make_phantom();
  std::fill(phantom.values().begin(), phantom.values().end(), 1.25f);
  const VolumeU16 frame = m.image(phantom, 0);
  EXPECT_EQ(frame.dims(), spec.size);
  EXPECT_TRUE(frame.voxel_size_um().isApprox(spec.voxel_size_um));
  // 16 fine voxels of 1.25 particles: s = 20, grey = offset + QE · photons_per_particle · s.
  const double expected = std::floor(100.0 + 0.8 * 2.0 * 20.0 + 0.5);
  for (std::uint16_t g : frame.values()) ASSERT_EQ(g, expected);
  EXPECT_EQ(m.stage_timings()[0].second.calls, 1);
}

TEST(Microscope, BlurKeepsTheInteriorOfAFlatPhantomAndDarkensItsBorders) {
  OpticsEffects optics;
  optics.blur = true;
  Microscope m(small_microscope(), optics, Vec3::Zero(), RandomStream(1));
  Volume phantom = m.make_phantom();
  std::fill(phantom.values().begin(), phantom.values().end(), 1.0f);
  const Volume s = m.signal(phantom);
  EXPECT_NEAR(s(20, 16, 3), 16.0, 16.0 * 1e-4);  // the PSF has unit sum
  EXPECT_LT(s(0, 16, 3), 0.8 * 16.0);            // zero outside the volume, not wrapped
  EXPECT_LT(s(20, 16, 0), 0.95 * 16.0);
}

TEST(Microscope, IlluminationFallsOffTowardsTheCorners) {
  OpticsEffects optics;
  optics.illumination = true;
  MicroscopeSpec spec = small_microscope();
  spec.illumination_falloff = 0.4;
  Microscope m(spec, optics, Vec3::Zero(), RandomStream(1));
  Volume phantom = m.make_phantom();
  std::fill(phantom.values().begin(), phantom.values().end(), 1.0f);
  const Volume s = m.signal(phantom);
  EXPECT_NEAR(s(0, 0, 2) / 16.0, 1.0 - 0.4, 0.03);
  EXPECT_NEAR(s(20, 16, 2) / 16.0, 1.0, 0.003);
  EXPECT_FLOAT_EQ(s(0, 0, 0), s(0, 0, 5));
}

Volume textured_phantom(const Microscope& m) {
  Volume phantom = m.make_phantom();
  for (int k = 0; k < phantom.nz(); ++k) {
    for (int j = 0; j < phantom.ny(); ++j) {
      for (int i = 0; i < phantom.nx(); ++i) {
        phantom(i, j, k) =
            static_cast<float>(3.0 + 2.0 * std::sin(0.3 * i) * std::cos(0.2 * j + 0.5 * k));
      }
    }
  }
  return phantom;
}

VolumeU16 full_frame(int threads, std::uint64_t seed, std::uint64_t frame) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  Scene scene;
  scene.info.seed = seed;
  scene.microscope = small_microscope();
  scene.effects.optics = {true, true, true, true, true, true};
  Microscope m(scene);
  Volume phantom = textured_phantom(m);
  return m.image(phantom, frame);
}

TEST(Microscope, SameSeedIdenticalFramesAndIndependentOfThreads) {
  const VolumeU16 a = full_frame(1, 7, 3);
  const VolumeU16 b = full_frame(2, 7, 3);
  const VolumeU16 c = full_frame(2, 7, 3);
  const VolumeU16 d = full_frame(2, 8, 3);
  const std::size_t bytes = a.size() * sizeof(std::uint16_t);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(b.data(), c.data(), bytes), 0);
  EXPECT_NE(std::memcmp(a.data(), d.data(), bytes), 0);
}

TEST(Microscope, AGaussianPsfBlursBySeparablePassesAndOtherPsfsByFft) {
  OpticsEffects optics;
  optics.blur = true;
  const MicroscopeSpec gaussian = small_microscope();
  const Microscope separable(gaussian, optics, Vec3::Zero(), RandomStream(1));
  EXPECT_NE(separable.separable_blur(), nullptr);
  EXPECT_EQ(separable.convolver(), nullptr);
  EXPECT_EQ(separable.separable_blur()->z_block(), 4);
  EXPECT_EQ(stage_names(separable)[0], "optics.blur");
  const Microscope forced(gaussian, optics, Vec3::Zero(), RandomStream(1), nullptr,
                          BlurMethod::fft);
  EXPECT_EQ(forced.separable_blur(), nullptr);
  EXPECT_NE(forced.convolver(), nullptr);
  MicroscopeSpec born_wolf = small_microscope();
  born_wolf.psf.model = PsfModel::born_wolf;
  const Microscope fft(born_wolf, optics, Vec3::Zero(), RandomStream(1));
  EXPECT_EQ(fft.separable_blur(), nullptr);
  EXPECT_NE(fft.convolver(), nullptr);
  // A Gaussian so wide (NA 0.1, no oversampling: 1 µm laterally on 0.126 µm voxels) that the
  // passes would cost more than the FFT.
  MicroscopeSpec wide = small_microscope();
  wide.oversampling = Vec3i(1, 1, 1);
  wide.psf.numerical_aperture = 0.1;
  wide.psf.confocal = false;
  const Microscope wide_fft(wide, optics, Vec3::Zero(), RandomStream(1));
  const auto factors = separate_kernel(*wide_fft.psf());
  ASSERT_TRUE(factors.has_value());
  EXPECT_GT(SeparableBlur::taps_per_voxel(*factors, 1), SeparableBlur::kFftCheaperAboveTaps);
  EXPECT_EQ(wide_fft.separable_blur(), nullptr);
  EXPECT_NE(wide_fft.convolver(), nullptr);
}

TEST(Microscope, SeparableSignalEqualsTheFftSignal) {
  // The fused path (axial blur and sum, lateral blur, illumination, lateral sum) against the
  // FFT path on the phantom grid (blur, illumination, sum of whole blocks): the same signal up
  // to float rounding, with and without illumination, for z oversampling 1 and more.
  for (const Vec3i& oversampling : {Vec3i(2, 2, 4), Vec3i(1, 1, 1), Vec3i(3, 2, 2)}) {
    for (bool illumination : {false, true}) {
      MicroscopeSpec spec = small_microscope();
      spec.oversampling = oversampling;
      spec.illumination_falloff = 0.4;
      OpticsEffects optics;
      optics.blur = true;
      optics.illumination = illumination;
      Microscope separable(spec, optics, Vec3::Zero(), RandomStream(1));
      Microscope fft(spec, optics, Vec3::Zero(), RandomStream(1), nullptr, BlurMethod::fft);
      ASSERT_NE(separable.separable_blur(), nullptr);
      const Volume phantom = textured_phantom(fft);
      const Volume a = separable.signal(phantom);
      const Volume b = fft.signal(phantom);
      ASSERT_TRUE(a.same_grid(b));
      double worst = 0.0, scale = 0.0;
      for (std::size_t n = 0; n < a.size(); ++n) {
        worst = std::max(worst, std::abs(double(a[n]) - double(b[n])));
        scale = std::max(scale, std::abs(double(b[n])));
      }
      EXPECT_LT(worst / scale, 1e-5) << oversampling.transpose() << " " << illumination;
      // Against a flat field the illumination is a 40 % fall-off in the corners: seen here.
      if (illumination) {
        EXPECT_LT(a(0, 0, 2), 0.7 * a(20, 16, 2)) << oversampling.transpose();
      }
    }
  }
}

TEST(Microscope, RejectsAMissingVoxelSize) {
  MicroscopeSpec spec = small_microscope();
  spec.has_voxel_size = false;
  EXPECT_THROW(Microscope(spec, OpticsEffects{}, Vec3::Zero(), RandomStream(1)), InputError);
  spec = small_microscope();
  spec.psf.model = PsfModel::file;
  OpticsEffects optics;
  optics.blur = true;
  EXPECT_THROW(Microscope(spec, optics, Vec3::Zero(), RandomStream(1)), InputError);
}

}  // namespace
}  // namespace filosim
