#include "render/psf_gaussian.h"

#include <cmath>
#include <numbers>

#include "render/psf_support.h"

namespace filosim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Zhang et al. 2007, nonparaxial widefield: k is the wavenumber in the medium, 2π n / λ.
GaussianPsfWidths widefield_nonparaxial(double wavelength_um, double na, double n) {
  const double k = kTwoPi * n / wavelength_um;
  const double c = std::cos(std::asin(na / n));
  const double c15 = std::pow(c, 1.5), c25 = std::pow(c, 2.5), c35 = std::pow(c, 3.5);
  const double c5 = std::pow(c, 5.0);
  GaussianPsfWidths w;
  w.sigma_lateral_um = 1.0 / (k * std::sqrt((4.0 - 7.0 * c15 + 3.0 * c35) / (7.0 * (1.0 - c15))));
  w.sigma_axial_um = 5.0 * std::sqrt(7.0) * (1.0 - c15) /
                     (k * std::sqrt(6.0 * (4.0 * c5 - 25.0 * c35 + 42.0 * c25 - 25.0 * c15 + 4.0)));
  return w;
}

GaussianPsfWidths widefield_paraxial(double wavelength_um, double na, double n) {
  const double k = kTwoPi / wavelength_um;
  return {std::sqrt(2.0) / (k * na), 2.0 * std::sqrt(6.0) * n / (k * na * na)};
}

}  // namespace

GaussianPsfWidths gaussian_psf_widths(const PsfSpec& spec) {
  check_psf_optics(spec);
  const double na = spec.numerical_aperture, n = spec.immersion_index;
  const GaussianPsfWidths em = widefield_nonparaxial(spec.emission_wavelength_um, na, n);
  if (!spec.confocal) return em;
  const GaussianPsfWidths ex = widefield_nonparaxial(spec.excitation_wavelength_um, na, n);
  const double r = pinhole_radius_um(spec);
  const double s2em = em.sigma_lateral_um * em.sigma_lateral_um;
  const double s2ex = ex.sigma_lateral_um * ex.sigma_lateral_um;
  // e / r² written with expm1 so that small pinholes keep their precision; a huge pinhole gives
  // e = inf and σ_r = σ_r,ex (the widefield limit of a confocal with the pinhole wide open).
  const double e = 2.0 * s2em * s2em * std::expm1(r * r / (2.0 * s2em));
  GaussianPsfWidths w;
  w.sigma_lateral_um = std::sqrt(s2ex / (1.0 + r * r * s2ex / e));
  w.sigma_axial_um =
      ex.sigma_axial_um * em.sigma_axial_um / std::hypot(ex.sigma_axial_um, em.sigma_axial_um);
  return w;
}

GaussianPsfWidths gaussian_psf_widths_paraxial(const PsfSpec& spec) {
  check_psf_optics(spec);
  const double na = spec.numerical_aperture, n = spec.immersion_index;
  if (!spec.confocal) return widefield_paraxial(spec.emission_wavelength_um, na, n);
  const double r = pinhole_radius_um(spec);
  const double kem = kTwoPi / spec.emission_wavelength_um;
  const double c1 = kTwoPi / spec.excitation_wavelength_um * r * na;
  const double c2 = kem * r * na;
  const double j0 = std::cyl_bessel_j(0.0, c2), j1 = std::cyl_bessel_j(1.0, c2);
  const double q = j0 * j0 + j1 * j1 - 1.0;
  const double r2 = r * r;
  GaussianPsfWidths w;
  w.sigma_lateral_um =
      std::sqrt(2.0 / (c1 * c1 / r2 + (4.0 * c2 * j0 * j1 - 8.0 * j1 * j1) / (r2 * q)));
  w.sigma_axial_um =
      2.0 * std::sqrt(6.0 / (c1 * c1 * na * na / (r2 * n * n) -
                             (48.0 * c2 * c2 * (j0 * j0 + j1 * j1) - 192.0 * j1 * j1) /
                                 (n * n * kem * kem * r2 * r2 * q)));
  return w;
}

Volume gaussian_psf(const GaussianPsfWidths& widths, const Vec3& voxel_size_um,
                    const Vec3& max_half_extent_um, double cutoff) {
  const double sr = widths.sigma_lateral_um, sz = widths.sigma_axial_um;
  // exp(−d² / 2σ²) = cutoff at d = σ √(2 ln(1 / cutoff)); one voxel more so the cut is decided
  // by the values, not by the box.
  const double reach = std::sqrt(2.0 * std::log(1.0 / cutoff));
  const Vec3 wanted = Vec3(sr, sr, sz) * reach + voxel_size_um;
  Volume psf = centred_psf_grid(psf_half_extent_voxels(wanted, max_half_extent_um, voxel_size_um),
                                voxel_size_um);
  const Vec3i c = psf.dims() / 2;
  for (int k = 0; k < psf.nz(); ++k) {
    const double z = (k - c.z()) * voxel_size_um.z();
    for (int j = 0; j < psf.ny(); ++j) {
      const double y = (j - c.y()) * voxel_size_um.y();
      for (int i = 0; i < psf.nx(); ++i) {
        const double x = (i - c.x()) * voxel_size_um.x();
        psf(i, j, k) = static_cast<float>(
            std::exp(-(x * x + y * y) / (2.0 * sr * sr) - z * z / (2.0 * sz * sz)));
      }
    }
  }
  return crop_and_normalise_psf(psf, cutoff);
}

}  // namespace filosim
