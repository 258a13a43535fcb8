#include "render/psf_born_wolf.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <tbb/parallel_for.h>

#include "render/psf_gaussian.h"
#include "render/psf_support.h"

namespace filosim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// 8-point Gauss–Legendre rule on [−1, 1] (nodes ±x, weights w).
constexpr std::array<double, 4> kGlNodes = {0.1834346424956498, 0.5255324099163290,
                                            0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> kGlWeights = {0.3626837833783620, 0.3137066458778873,
                                              0.2223810344533745, 0.1012285362903763};

// ∫_a^b f by `panels` composite 8-point Gauss–Legendre panels.
template <class F>
auto integrate(F&& f, double a, double b, int panels) {
  const double h = (b - a) / panels;
  decltype(f(a)) sum{};
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * h, half = 0.5 * h;
    for (std::size_t q = 0; q < kGlNodes.size(); ++q) {
      sum += kGlWeights[q] * half * (f(mid - half * kGlNodes[q]) + f(mid + half * kGlNodes[q]));
    }
  }
  return sum;
}

// I(u, v) in Born & Wolf's optical units. One panel per ~π of phase keeps the 8-point rule at
// ~1e-10 relative accuracy.
double intensity_uv(double u, double v) {
  const int panels = 2 + static_cast<int>(std::ceil((v + 0.5 * u) / std::numbers::pi));
  const auto amplitude = integrate(
      [u, v](double rho) {
        return std::polar(std::cyl_bessel_j(0.0, v * rho) * rho, -0.5 * u * rho * rho);
      },
      0.0, 1.0, panels);
  return std::norm(2.0 * amplitude);
}

// I on the table r_m = m dr (m < rows), z_k = k dz (k < planes), row-major in k.
struct RadialTable {
  double dr = 0.0;
  int rows = 0;
  int planes = 0;
  std::vector<double> values;
  double at(double r, int k) const {
    const double t = r / dr;
    const int m = static_cast<int>(t);
    if (m >= rows - 1) return 0.0;
    const double f = t - m;
    const double* p = values.data() + static_cast<std::size_t>(k) * rows + m;
    return (1.0 - f) * p[0] + f * p[1];
  }
};

RadialTable widefield_table(double wavelength_um, const PsfSpec& spec, double dr, int rows,
                            double dz, int planes) {
  RadialTable t{dr, rows, planes, std::vector<double>(static_cast<std::size_t>(rows) * planes)};
  const double k = kTwoPi / wavelength_um, na = spec.numerical_aperture;
  tbb::parallel_for(0, planes, [&](int plane) {
    const double u = k * na * na * plane * dz / spec.immersion_index;
    for (int m = 0; m < rows; ++m) {
      t.values[static_cast<std::size_t>(plane) * rows + m] = intensity_uv(u, k * na * m * dr);
    }
  });
  return t;
}

// ∫_{|s| < R} I_em(|r − s|, z_k) d²s on the table's rows. With the emission PSF radially
// symmetric this is ∫ I_em(t) 2θ(t) t dt over the circles of radius t about r, 2θ(t) being
// the angle of such a circle inside the pinhole: θ = π where the circle lies inside,
// cos θ = (r² + t² − R²) / (2 r t) where it crosses the rim. Gauss–Legendre panels of about
// one table step, split at the crossings so that no panel straddles a kink.
RadialTable pinhole_filtered(const RadialTable& em, double pinhole_um, int rows) {
  RadialTable t{em.dr, rows, em.planes,
                std::vector<double>(static_cast<std::size_t>(rows) * em.planes)};
  const double R = pinhole_um;
  const auto panels = [&](double a, double b) {
    return 1 + static_cast<int>(std::ceil((b - a) / em.dr));
  };
  tbb::parallel_for(0, em.planes, [&](int plane) {
    const auto inside = [&](double radius) {
      return 2.0 * std::numbers::pi * radius * em.at(radius, plane);
    };
    for (int m = 0; m < rows; ++m) {
      const double r = m * em.dr;
      double value = 0.0;
      const double full = std::max(0.0, R - r);  // circles of radius < R − r lie inside
      if (full > 0.0) value += integrate(inside, 0.0, full, panels(0.0, full));
      const double a = std::abs(r - R), b = r + R;
      if (r > 0.0 && b > a) {
        const auto crossing = [&](double radius) {
          const double c = (r * r + radius * radius - R * R) / (2.0 * r * radius);
          return 2.0 * std::acos(std::clamp(c, -1.0, 1.0)) * radius * em.at(radius, plane);
        };
        value += integrate(crossing, a, b, panels(a, b));
      }
      t.values[static_cast<std::size_t>(plane) * rows + m] = value;
    }
  });
  return t;
}

}  // namespace

double born_wolf_intensity(double r_um, double z_um, double wavelength_um,
                           double numerical_aperture, double immersion_index) {
  const double k = kTwoPi / wavelength_um;
  const double u = k * numerical_aperture * numerical_aperture * std::abs(z_um) / immersion_index;
  return intensity_uv(u, k * numerical_aperture * std::abs(r_um));
}

Volume born_wolf_psf(const PsfSpec& spec, const Vec3& voxel_size_um, const Vec3& max_half_extent_um,
                     double cutoff) {
  const GaussianPsfWidths g = gaussian_psf_widths(spec);  // also checks the optics
  constexpr double kReachInSigma = 12.0;
  const Vec3 wanted =
      kReachInSigma * Vec3(g.sigma_lateral_um, g.sigma_lateral_um, g.sigma_axial_um);
  Volume psf = centred_psf_grid(psf_half_extent_voxels(wanted, max_half_extent_um, voxel_size_um),
                                voxel_size_um);
  const Vec3i c = psf.dims() / 2;
  // Radial tables fine enough for linear interpolation (8 rows per lateral voxel), on the
  // grid's own z planes (the PSF is symmetric in z).
  const double dr = std::min(voxel_size_um.x(), voxel_size_um.y()) / 8.0;
  const double r_max = std::hypot(c.x() * voxel_size_um.x(), c.y() * voxel_size_um.y());
  const int rows = static_cast<int>(std::ceil(r_max / dr)) + 2;
  const int planes = c.z() + 1;
  RadialTable table;
  if (!spec.confocal) {
    table = widefield_table(spec.emission_wavelength_um, spec, dr, rows, voxel_size_um.z(), planes);
  } else {
    const double pinhole = pinhole_radius_um(spec);
    const int em_rows = rows + static_cast<int>(std::ceil(pinhole / dr)) + 1;
    const RadialTable em =
        widefield_table(spec.emission_wavelength_um, spec, dr, em_rows, voxel_size_um.z(), planes);
    table =
        widefield_table(spec.excitation_wavelength_um, spec, dr, rows, voxel_size_um.z(), planes);
    const RadialTable detection = pinhole_filtered(em, pinhole, rows);
    for (std::size_t n = 0; n < table.values.size(); ++n) table.values[n] *= detection.values[n];
  }
  for (int k = 0; k < psf.nz(); ++k) {
    const int plane = std::abs(k - c.z());
    for (int j = 0; j < psf.ny(); ++j) {
      const double y = (j - c.y()) * voxel_size_um.y();
      for (int i = 0; i < psf.nx(); ++i) {
        const double x = (i - c.x()) * voxel_size_um.x();
        psf(i, j, k) = static_cast<float>(table.at(std::hypot(x, y), plane));
      }
    }
  }
  return crop_and_normalise_psf(psf, cutoff);
}

}  // namespace filosim
