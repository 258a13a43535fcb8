#pragma once
// The virtual microscope (paper Sect. 2.4; Svoboda et al. 2009): one call per frame turns the
// phantom into grey levels,
//   phantom ─blur (PSF)─▶ ─illumination─▶ ─integration over output voxels─▶ camera ─▶ frame
// built only with the stages that effects.optics calls for: without "blur" no PSF is made and
// nothing is planned, without "illumination" no field exists. The camera (integration and grey
// levels) always runs; its noise terms follow the effects (camera.h).
//
// A separable PSF (the Gaussian) blurs by 1D passes fused with the integration along z
// (separable_blur.h), unless it is so wide that the FFT is cheaper: the illumination is
// z-invariant, so the order of those steps does not change the signal beyond float rounding.
// Then "optics.blur" includes the axial sum and "optics.camera.integration" is the lateral sum
// only. Any other PSF blurs by FFT (convolution.h) on the phantom grid, and the integration
// sums whole blocks.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/random.h"
#include "common/types.h"
#include "render/camera.h"
#include "render/convolution.h"
#include "render/illumination.h"
#include "render/separable_blur.h"
#include "render/volume.h"
#include "scene/scene.h"

namespace filosim {

/// Calls and seconds of one stage, for run.json "stages".
struct StageTiming {
  long calls = 0;
  double seconds = 0.0;
};

/// How the blur is computed.
enum class BlurMethod {
  automatic,  ///< separable passes when the PSF is separable and they are cheaper, else the FFT
  fft,        ///< always the FFT on the phantom grid (the reference, for tests and benchmarks)
};

class Microscope {
 public:
  /// The microscope of `spec` (voxel_size and size required) imaging the box that starts at
  /// `origin_um`. `camera_stream` is the camera's named substream of the scene seed;
  /// `measured_psf` the stack of psf.file (voxel size psf.voxel_size) when psf.model = "file".
  /// Throws InputError for bad settings.
  Microscope(const MicroscopeSpec& spec, const OpticsEffects& effects, const Vec3& origin_um,
             RandomStream camera_stream, const Volume* measured_psf = nullptr,
             BlurMethod blur_method = BlurMethod::automatic);
  /// The same for a scene: its [microscope], effects.optics, domain.min and the camera
  /// substream RandomStream(scene.info.seed).child("camera").
  explicit Microscope(const Scene& scene, const Volume* measured_psf = nullptr,
                      BlurMethod blur_method = BlurMethod::automatic);
  ~Microscope();

  /// An empty phantom on the phantom grid (size × oversampling voxels of voxel_size /
  /// oversampling, origin at the imaged box's corner).
  Volume make_phantom() const;

  /// Frame `frame` of `phantom` (on the phantom grid; left unchanged).
  VolumeU16 image(const Volume& phantom, std::uint64_t frame) {
    VolumeU16 grey;
    image(phantom, frame, grey);
    return grey;
  }
  /// The same into `grey`, whose storage is reused when it has the frame's size.
  void image(const Volume& phantom, std::uint64_t frame, VolumeU16& grey);

  /// The signal before the camera: blurred, illuminated, integrated over the output voxels
  /// (particles per output voxel).
  Volume signal(const Volume& phantom);

  const Camera& camera() const { return camera_; }
  /// The PSF on the phantom grid; nullptr without "blur".
  const Volume* psf() const { return psf_ ? &*psf_ : nullptr; }
  /// The blur's FFT convolver, or its separable passes: at most one of them, none without
  /// "blur".
  const FftConvolver* convolver() const { return convolver_.get(); }
  const SeparableBlur* separable_blur() const { return separable_.get(); }
  const Vec3i& phantom_dims() const { return phantom_dims_; }
  /// Stage names as in docs/outputs.md ("optics.blur", "optics.illumination", "optics.camera", and
  /// "optics.camera.integration" below the camera), only for the stages that were built.
  std::vector<std::pair<std::string, StageTiming>> stage_timings() const;

 private:
  // integrated_ ← the signal of `phantom`, by the separable or the phantom-grid path.
  void form_signal(const Volume& phantom);
  void form_signal_separable(const Volume& phantom);
  void form_signal_on_phantom_grid(const Volume& phantom);

  Vec3i phantom_dims_;
  Vec3 phantom_voxel_um_;
  Vec3 origin_um_;
  Vec3i oversampling_;
  std::optional<Volume> psf_;
  std::unique_ptr<FftConvolver> convolver_;
  std::unique_ptr<SeparableBlur> separable_;
  std::optional<Illumination> illumination_;
  Camera camera_;
  Volume fine_;        // the blurred and illuminated phantom (phantom-grid path), reused
  Volume z_summed_;    // the same summed along z (separable path), reused
  Volume integrated_;  // reused across frames
  StageTiming blur_time_, illumination_time_, camera_time_, integration_time_;
};

}  // namespace filosim
