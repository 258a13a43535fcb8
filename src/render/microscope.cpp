#include "render/microscope.h"

#include <stdexcept>

#include "common/error.h"
#include "common/stopwatch.h"
#include "render/psf.h"
#include "render/separable_kernel.h"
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
                       const Volume* measured_psf, BlurMethod blur_method)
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
    const std::optional<SeparableKernel> factors =
        blur_method == BlurMethod::automatic ? separate_kernel(*psf_) : std::nullopt;
    if (factors && SeparableBlur::taps_per_voxel(*factors, oversampling_.z()) <=
                       SeparableBlur::kFftCheaperAboveTaps) {
      separable_ = std::make_unique<SeparableBlur>(phantom_dims_, *factors, oversampling_.z());
    } else {
      convolver_ = std::make_unique<FftConvolver>(phantom_dims_, *psf_);
    }
  }
  if (effects.illumination) {
    illumination_.emplace(spec.illumination_model, spec.illumination_falloff, phantom_dims_.x(),
                          phantom_dims_.y(), phantom_voxel_um_);
  }
}

Microscope::Microscope(const Scene& scene, const Volume* measured_psf, BlurMethod blur_method)
    : Microscope(scene.microscope, scene.effects.optics, scene.info.domain_min_um,
                 RandomStream(scene.info.seed).child("camera"), measured_psf, blur_method) {}

Microscope::~Microscope() = default;

Volume Microscope::make_phantom() const {
  return Volume(phantom_dims_, phantom_voxel_um_, origin_um_);
}

void Microscope::form_signal(const Volume& phantom) {
  if (phantom.dims() != phantom_dims_) {
    throw std::invalid_argument("Microscope: the phantom is not on the phantom grid");
  }
  if (separable_) {
    form_signal_separable(phantom);
  } else {
    form_signal_on_phantom_grid(phantom);
  }
}

void Microscope::form_signal_separable(const Volume& phantom) {
  timed(blur_time_, [&] { separable_->blur_and_sum_z(phantom, z_summed_); });
  if (illumination_) timed(illumination_time_, [&] { illumination_->apply(z_summed_); });
  const Vec3i lateral(oversampling_.x(), oversampling_.y(), 1);
  timed(integration_time_, [&] { integrate_over_output_voxels(z_summed_, lateral, integrated_); });
}

void Microscope::form_signal_on_phantom_grid(const Volume& phantom) {
  const Volume* fine = &phantom;
  if (convolver_) {
    timed(blur_time_, [&] { convolver_->convolve(phantom, fine_); });
    fine = &fine_;
  }
  if (illumination_) {
    timed(illumination_time_, [&] {
      if (fine != &fine_) fine_ = phantom;  // the phantom stays the caller's
      illumination_->apply(fine_);
    });
    fine = &fine_;
  }
  timed(integration_time_,
        [&] { integrate_over_output_voxels(*fine, oversampling_, integrated_); });
}

Volume Microscope::signal(const Volume& phantom) {
  form_signal(phantom);
  return integrated_;
}

void Microscope::image(const Volume& phantom, std::uint64_t frame, VolumeU16& grey) {
  const double integration_before = integration_time_.seconds;
  form_signal(phantom);
  timed(camera_time_, [&] { camera_.expose(integrated_, frame, grey); });
  // optics.camera holds its integration (docs/outputs.md: a finer split lies within its stage).
  camera_time_.seconds += integration_time_.seconds - integration_before;
}

std::vector<std::pair<std::string, StageTiming>> Microscope::stage_timings() const {
  std::vector<std::pair<std::string, StageTiming>> out;
  if (convolver_ || separable_) out.emplace_back("optics.blur", blur_time_);
  if (illumination_) out.emplace_back("optics.illumination", illumination_time_);
  out.emplace_back("optics.camera", camera_time_);
  out.emplace_back("optics.camera.integration", integration_time_);
  return out;
}

}  // namespace filosim
