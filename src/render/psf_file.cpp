#include "render/psf_file.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/units.h"
#include "render/psf_support.h"

namespace filosim {
namespace {

// Trilinear interpolation of `v` at continuous voxel-centre coordinates p (voxel (i, j, k) has
// its centre at p = (i, j, k)); 0 beyond the outer voxel centres.
double trilinear(const Volume& v, const Vec3& p) {
  const Vec3 f = p.array().floor();
  const Vec3i base = f.cast<int>();
  const Vec3 t = p - f;
  double sum = 0.0;
  for (int c = 0; c < 8; ++c) {
    const Vec3i q = base + Vec3i(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    if ((q.array() < 0).any() || (q.array() >= v.dims().array()).any()) continue;
    const double w = ((c & 1) ? t.x() : 1.0 - t.x()) * ((c & 2) ? t.y() : 1.0 - t.y()) *
                     ((c & 4) ? t.z() : 1.0 - t.z());
    sum += w * std::max(0.0f, v(q.x(), q.y(), q.z()));
  }
  return sum;
}

std::string format_vector(const Vec3& v) {
  return format_double(v.x()) + " x " + format_double(v.y()) + " x " + format_double(v.z());
}

// Centroid, in voxel-centre coordinates, of the voxels at or above half the peak.
Vec3 focus_of(const Volume& v) {
  const double peak = volume_max(v);
  if (!(peak > 0.0)) {
    throw InputError(SourceLocation{"", 0, 0, "microscope.psf.file"},
                     "the measured PSF has no positive value");
  }
  Vec3 weighted = Vec3::Zero();
  double total = 0.0;
  for (int k = 0; k < v.nz(); ++k) {
    for (int j = 0; j < v.ny(); ++j) {
      for (int i = 0; i < v.nx(); ++i) {
        const double x = v(i, j, k);
        if (x < 0.5 * peak) continue;
        weighted += x * Vec3(i, j, k);
        total += x;
      }
    }
  }
  return weighted / total;
}

}  // namespace

Volume resample_measured_psf(const Volume& measured, const Vec3& voxel_size_um,
                             const Vec3& max_half_extent_um, double cutoff) {
  if (measured.empty()) {
    throw InputError(SourceLocation{"", 0, 0, "microscope.psf.file"}, "the measured PSF is empty");
  }
  const Vec3& in_voxel = measured.voxel_size_um();
  if (!(in_voxel.minCoeff() > 0.0)) {
    throw InputError(SourceLocation{"", 0, 0, "microscope.psf.voxel_size"}, "must be > 0");
  }
  // A NaN or an infinity (a float stack can hold them) has no focus and no resampling.
  const float* values = measured.data();
  if (!std::all_of(values, values + measured.dims().prod(),
                   [](float x) { return std::isfinite(x); })) {
    throw InputError(SourceLocation{"", 0, 0, "microscope.psf.file"},
                     "the measured PSF holds a value that is not finite (NaN or infinity)");
  }
  const Vec3 focus = focus_of(measured);
  // Reach: the farther side of the stack from the focus.
  const Vec3 far_side = focus.cwiseMax((measured.dims() - Vec3i::Ones()).cast<double>() - focus)
                            .cwiseProduct(in_voxel);
  Volume psf = centred_psf_grid(psf_half_extent_voxels(far_side, max_half_extent_um, voxel_size_um),
                                voxel_size_um);
  const Vec3i c = psf.dims() / 2;
  Vec3i sub;
  for (int a = 0; a < 3; ++a) {
    sub[a] = std::clamp(static_cast<int>(std::ceil(2.0 * voxel_size_um[a] / in_voxel[a])), 2, 16);
  }
  const double inv_count = 1.0 / (sub.x() * sub.y() * sub.z());
  for (int k = 0; k < psf.nz(); ++k) {
    for (int j = 0; j < psf.ny(); ++j) {
      for (int i = 0; i < psf.nx(); ++i) {
        double sum = 0.0;
        for (int sk = 0; sk < sub.z(); ++sk) {
          for (int sj = 0; sj < sub.y(); ++sj) {
            for (int si = 0; si < sub.x(); ++si) {
              // Offset of the sub-sample from the focus [µm], then stack coordinates.
              const Vec3 offset =
                  (Vec3(i - c.x(), j - c.y(), k - c.z()) +
                   ((Vec3(si, sj, sk).array() + 0.5) / sub.cast<double>().array() - 0.5).matrix())
                      .cwiseProduct(voxel_size_um);
              sum += trilinear(measured, focus + offset.cwiseQuotient(in_voxel));
            }
          }
        }
        psf(i, j, k) = static_cast<float>(sum * inv_count);
      }
    }
  }
  // A stack voxel far finer than the grid's leaves every sub-sample outside the stack (or a
  // nearly dark stack underflows): the scene's voxel sizes are wrong, not the program.
  if (!(volume_max(psf) > 0.0)) {
    throw InputError(SourceLocation{"", 0, 0, "microscope.psf.voxel_size"},
                     "the measured PSF (voxel " + format_vector(in_voxel) +
                         " um) resampled onto the phantom grid (voxel " +
                         format_vector(voxel_size_um) + " um) is zero everywhere");
  }
  return crop_and_normalise_psf(psf, cutoff);
}

}  // namespace filosim
