#include "render/psf_support.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "common/error.h"

namespace filosim {
namespace {

SourceLocation key(const std::string& name) {
  return SourceLocation{"", 0, 0, "microscope.psf." + name};
}

}  // namespace

void check_psf_optics(const PsfSpec& spec) {
  DiagnosticList problems;
  if (!(spec.numerical_aperture > 0.0)) {
    problems.error(key("numerical_aperture"), "must be > 0");
  }
  if (!(spec.immersion_index > spec.numerical_aperture)) {
    problems.error(key("immersion_index"), "must exceed the numerical aperture (NA = n sin α)");
  }
  if (!(spec.emission_wavelength_um > 0.0)) {
    problems.error(key("emission_wavelength"), "must be > 0");
  }
  if (spec.confocal && !(spec.excitation_wavelength_um > 0.0)) {
    problems.error(key("excitation_wavelength"), "must be > 0");
  }
  if (spec.confocal && !(spec.pinhole_airy_units > 0.0)) {
    problems.error(key("pinhole"), "must be > 0 Airy units");
  }
  problems.throw_if_errors();
}

double pinhole_radius_um(const PsfSpec& spec) {
  return 0.5 * spec.pinhole_airy_units * 1.22 * spec.emission_wavelength_um /
         spec.numerical_aperture;
}

Volume centred_psf_grid(const Vec3i& half_extent_voxels, const Vec3& voxel_size_um) {
  const Vec3i dims = 2 * half_extent_voxels + Vec3i::Ones();
  const Vec3 origin =
      -(half_extent_voxels.cast<double>().array() + 0.5).matrix().cwiseProduct(voxel_size_um);
  return Volume(dims, voxel_size_um, origin);
}

Vec3i psf_half_extent_voxels(const Vec3& half_extent_um, const Vec3& max_half_extent_um,
                             const Vec3& voxel_size_um) {
  Vec3i h;
  for (int a = 0; a < 3; ++a) {
    const double wanted = std::ceil(half_extent_um[a] / voxel_size_um[a]);
    const double limit = std::floor(max_half_extent_um[a] / voxel_size_um[a]);
    h[a] = static_cast<int>(std::max(0.0, std::min({wanted, limit, 1.0e6})));
  }
  return h;
}

Volume crop_and_normalise_psf(const Volume& psf, double cutoff) {
  assert(psf.nx() % 2 == 1 && psf.ny() % 2 == 1 && psf.nz() % 2 == 1);
  const Vec3i c = psf.dims() / 2;
  double peak = 0.0;
  for (float v : psf.values()) {
    if (!(v >= 0.0f) || !std::isfinite(v)) {
      throw NumericalError("PSF has a negative or non-finite value");
    }
    peak = std::max(peak, static_cast<double>(v));
  }
  if (!(peak > 0.0)) throw NumericalError("PSF is zero everywhere");
  Vec3i half = Vec3i::Zero();
  const double level = cutoff * peak;
  for (int k = 0; k < psf.nz(); ++k) {
    for (int j = 0; j < psf.ny(); ++j) {
      const float* row = psf.row(j, k);
      for (int i = 0; i < psf.nx(); ++i) {
        if (row[i] < level) continue;
        half = half.cwiseMax(Vec3i(std::abs(i - c.x()), std::abs(j - c.y()), std::abs(k - c.z())));
      }
    }
  }
  Volume out = centred_psf_grid(half, psf.voxel_size_um());
  const Vec3i shift = c - half;
  double sum = 0.0;
  for (int k = 0; k < out.nz(); ++k) {
    for (int j = 0; j < out.ny(); ++j) {
      for (int i = 0; i < out.nx(); ++i) {
        const float v = psf(i + shift.x(), j + shift.y(), k + shift.z());
        out(i, j, k) = v;
        sum += v;
      }
    }
  }
  const double scale = 1.0 / sum;
  for (float& v : out.values()) v = static_cast<float>(v * scale);
  return out;
}

}  // namespace filosim
