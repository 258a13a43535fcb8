#include "render/microscope.h"

#include <stdexcept>

#include "common/error.h"
#include "common/stopwatch.h"
#include "render/psf.h"
#include "render/voxel_integration.h"

namespace filosim {
namespace {

const MicroscopeSpec& checked(const MicroscopeSpec& spec) {
  DiagnosticList problems;
  if (!spec.has_voxel_size || !(spec.voxel_size_um.minCoeff() > 0.0)) {
    problems.error(SourceLocation{"", 0, 0, "microscope.voxel_size"},
                   "a positive voxel size is needed to image the scene");
  }
  if (!(spec.size.minCoeff() > 0)) {
    problems.error(SourceLocation{"", 0, 0, "microscope.size"}, "must be > 0 voxels per axis");
  }
  if (!(spec.oversampling.minCoeff() >= 1)) {
    problems.error(SourceLocation{"", 0, 0, "microscope.oversampling"}, "must be >= 1 per axis");
  }
  problems.throw_if_errors();
  return spec;
}

template <class F>
void timed(StageTiming& t, F&& f) {
  Stopwatch clock;
  f();
  t.seconds += clock.seconds();
  ++t.calls;
}

}  // namespace

Microscope::Microscope(const MicroscopeSpec& spec, const OpticsEffects& effects,
                       const Vec3& origin_um, RandomStream camera_stream,
                       const Volume* measured_psf)
    : phantom_dims_(checked(spec).size.cwiseProduct(spec.oversampling)),
      phantom_voxel_um_(spec.voxel_size_um.cwiseQuotient(spec.oversampling.cast<double>())),
      origin_um_(origin_um),
      oversampling_(spec.oversampling),
      camera_(spec.camera, effects, camera_stream) {
  if (effects.blur) {
    PsfSampling sampling;
    sampling.voxel_size_um = phantom_voxel_um_;
    // Beyond the largest distance between two phantom voxels a PSF changes nothing.
    sampling.max_half_extent_um =
        (phantom_dims_ - Vec3i::Ones()).cast<double>().cwiseProduct(phantom_voxel_um_);
    psf_ = make_psf(spec.psf, sampling, measured_psf);
    convolver_ = std::make_unique<FftConvolver>(phantom_dims_, *psf_);
  }
  if (effects.illumination) {
    illumination_.emplace(spec.illumination_model, spec.illumination_falloff, phantom_dims_.x(),
                          phantom_dims_.y(), phantom_voxel_um_);
  }
}

Microscope::Microscope(const Scene& scene, const Volume* measured_psf)
    : Microscope(scene.microscope, scene.effects.optics, scene.info.domain_min_um,
                 RandomStream(scene.info.seed).child("camera"), measured_psf) {}

Microscope::~Microscope() = default;

Volume Microscope::make_phantom() const {
  return Volume(phantom_dims_, phantom_voxel_um_, origin_um_);
}

void Microscope::blur_and_illuminate(Volume& phantom) {
  if (phantom.dims() != phantom_dims_) {
    throw std::invalid_argument("Microscope: the phantom is not on the phantom grid");
  }
  if (convolver_) timed(blur_time_, [&] { convolver_->convolve(phantom); });
  if (illumination_) timed(illumination_time_, [&] { illumination_->apply(phantom); });
}

void Microscope::integrate(const Volume& phantom) {
  timed(integration_time_,
        [&] { integrate_over_output_voxels(phantom, oversampling_, integrated_); });
}

Volume Microscope::signal(Volume& phantom) {
  blur_and_illuminate(phantom);
  integrate(phantom);
  return integrated_;
}

void Microscope::image(Volume& phantom, std::uint64_t frame, VolumeU16& grey) {
  blur_and_illuminate(phantom);
  timed(camera_time_, [&] {
    integrate(phantom);
    camera_.expose(integrated_, frame, grey);
  });
}

std::vector<std::pair<std::string, StageTiming>> Microscope::stage_timings() const {
  std::vector<std::pair<std::string, StageTiming>> out;
  if (convolver_) out.emplace_back("optics.blur", blur_time_);
  if (illumination_) out.emplace_back("optics.illumination", illumination_time_);
  out.emplace_back("optics.camera", camera_time_);
  out.emplace_back("optics.camera.integration", integration_time_);
  return out;
}

}  // namespace filosim
