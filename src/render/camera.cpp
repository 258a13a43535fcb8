#include "render/camera.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

#include <tbb/parallel_for.h>

#include "common/error.h"

namespace filosim {
namespace {

void check_camera(const CameraSpec& c) {
  DiagnosticList problems;
  const auto key = [](const char* name) {
    return SourceLocation{"", 0, 0, std::string("microscope.camera.") + name};
  };
  const auto non_negative = [&](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v)) problems.error(key(name), "must be >= 0");
  };
  non_negative(c.photons_per_particle, "photons_per_particle");
  non_negative(c.background, "background");
  non_negative(c.dark_current, "dark_current");
  non_negative(c.readout_noise, "readout_noise");
  if (!(c.quantum_efficiency >= 0.0 && c.quantum_efficiency <= 1.0)) {
    problems.error(key("quantum_efficiency"), "must be in [0, 1]");
  }
  if (!(c.gain > 0.0) || !std::isfinite(c.gain)) problems.error(key("gain"), "must be > 0");
  if (!std::isfinite(c.offset)) problems.error(key("offset"), "must be finite");
  if (c.bit_depth != 8 && c.bit_depth != 12 && c.bit_depth != 16) {
    problems.error(key("bit_depth"), "must be 8, 12 or 16");
  }
  problems.throw_if_errors();
}

}  // namespace

Camera::Camera(const CameraSpec& spec, const OpticsEffects& effects, RandomStream stream)
    : spec_(spec),
      effects_(effects),
      stream_(stream),
      exp_minus_dark_(std::exp(-spec.dark_current)) {
  check_camera(spec);
}

std::int64_t Camera::dark_electrons(RandomStream& voxel_stream) const {
  const double mean = spec_.dark_current;
  if (mean > 0.0 && mean < 10.0) return voxel_stream.poisson_by_multiplication(exp_minus_dark_);
  return voxel_stream.poisson(mean);
}

double Camera::grey_of(double signal, RandomStream& voxel_stream) const {
  if (!std::isfinite(signal)) throw NumericalError("camera: the signal has a non-finite value");
  double photons = spec_.photons_per_particle * std::max(0.0, signal);
  if (effects_.background) photons += spec_.background;
  const double expected = spec_.quantum_efficiency * photons;
  double electrons =
      effects_.shot_noise ? static_cast<double>(voxel_stream.poisson(expected)) : expected;
  if (effects_.dark_current) {
    electrons += static_cast<double>(dark_electrons(voxel_stream));
  }
  if (effects_.readout_noise) electrons += spec_.readout_noise * voxel_stream.normal();
  const double grey = std::floor(spec_.gain * electrons + spec_.offset + 0.5);
  return std::clamp(grey, 0.0, static_cast<double>(max_grey()));
}

void Camera::expose(const Volume& signal, std::uint64_t frame, VolumeU16& grey) const {
  if (grey.dims() != signal.dims()) grey = VolumeU16(signal.dims());
  grey.set_voxel_size_um(signal.voxel_size_um());
  grey.set_origin_um(signal.origin_um());
  const RandomStream frame_stream = stream_.child("frame", frame);
  tbb::parallel_for(0, signal.nz(), [&](int k) {
    for (int j = 0; j < signal.ny(); ++j) {
      const std::size_t first = signal.index(0, j, k);
      const float* in = signal.row(j, k);
      std::uint16_t* out = grey.row(j, k);
      for (int i = 0; i < signal.nx(); ++i) {
        RandomStream voxel = frame_stream.at(first + static_cast<std::size_t>(i));
        out[i] = static_cast<std::uint16_t>(grey_of(in[i], voxel));
      }
    }
  });
}

VolumeU8 narrow_to_u8(const VolumeU16& grey) {
  VolumeU8 out(grey.dims(), grey.voxel_size_um(), grey.origin_um());
  for (std::size_t n = 0; n < grey.size(); ++n) {
    if (grey[n] > 255) throw std::invalid_argument("narrow_to_u8: grey level above 255");
    out[n] = static_cast<std::uint8_t>(grey[n]);
  }
  return out;
}

}  // namespace filosim
