#pragma once
// The virtual microscope (paper Sect. 2.4; Svoboda et al. 2009): one call per frame turns the
// phantom into grey levels,
//   phantom ─blur (PSF, FFT)─▶ ─illumination─▶ ─integration over output voxels─▶ camera ─▶ frame
// built only with the stages that effects.optics calls for: without "blur" no PSF is made and
// nothing is planned, without "illumination" no field exists. The camera (integration and grey
// levels) always runs; its noise terms follow the effects (camera.h).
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
#include "render/volume.h"
#include "scene/scene.h"

namespace filosim {

/// Calls and seconds of one stage, for run.json "stages".
struct StageTiming {
  long calls = 0;
  double seconds = 0.0;
};

class Microscope {
 public:
  /// The microscope of `spec` (voxel_size and size required) imaging the box that starts at
  /// `origin_um`. `camera_stream` is the camera's named substream of the scene seed;
  /// `measured_psf` the stack of psf.file (voxel size psf.voxel_size) when psf.model = "file".
  /// Throws InputError for bad settings.
  Microscope(const MicroscopeSpec& spec, const OpticsEffects& effects, const Vec3& origin_um,
             RandomStream camera_stream, const Volume* measured_psf = nullptr);
  /// The same for a scene: its [microscope], effects.optics, domain.min and the camera
  /// substream RandomStream(scene.info.seed).child("camera").
  explicit Microscope(const Scene& scene, const Volume* measured_psf = nullptr);
  ~Microscope();

  /// An empty phantom on the phantom grid (size × oversampling voxels of voxel_size /
  /// oversampling, origin at the imaged box's corner).
  Volume make_phantom() const;

  /// Frame `frame` of `phantom` (on the phantom grid). The phantom is used as scratch: on
  /// return it holds the blurred, illuminated signal, so write it out before if needed.
  VolumeU16 image(Volume& phantom, std::uint64_t frame) {
    VolumeU16 grey;
    image(phantom, frame, grey);
    return grey;
  }
  /// The same into `grey`, whose storage is reused when it has the frame's size.
  void image(Volume& phantom, std::uint64_t frame, VolumeU16& grey);

  /// The signal before the camera: blurred, illuminated, integrated over the output voxels
  /// (particles per output voxel); `phantom` is scratch as above.
  Volume signal(Volume& phantom);

  const Camera& camera() const { return camera_; }
  /// The PSF on the phantom grid; nullptr without "blur".
  const Volume* psf() const { return psf_ ? &*psf_ : nullptr; }
  const FftConvolver* convolver() const { return convolver_.get(); }
  const Vec3i& phantom_dims() const { return phantom_dims_; }
  /// Stage names as in docs/outputs.md ("optics.blur", "optics.illumination", "optics.camera", and
  /// "optics.camera.integration" below the camera), only for the stages that were built.
  std::vector<std::pair<std::string, StageTiming>> stage_timings() const;

 private:
  void blur_and_illuminate(Volume& phantom);
  void integrate(const Volume& phantom);

  Vec3i phantom_dims_;
  Vec3 phantom_voxel_um_;
  Vec3 origin_um_;
  Vec3i oversampling_;
  std::optional<Volume> psf_;
  std::unique_ptr<FftConvolver> convolver_;
  std::optional<Illumination> illumination_;
  Camera camera_;
  Volume integrated_;  // reused across frames
  StageTiming blur_time_, illumination_time_, camera_time_, integration_time_;
};

}  // namespace filosim
