// PSF models: unit sum, support, the Gaussian widths of Zhang et al. 2007 against their limits
// and against the numerical Born–Wolf integral, and Born–Wolf against the Airy closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "render/psf.h"
#include "render/psf_born_wolf.h"
#include "render/psf_gaussian.h"

namespace filosim {
namespace {

constexpr double kFwhmPerSigma = 2.3548200450309493;  // 2 √(2 ln 2)

PsfSpec widefield(double na = 1.2, double n = 1.33) {
  PsfSpec s;
  s.confocal = false;
  s.numerical_aperture = na;
  s.immersion_index = n;
  return s;
}

// Full width at half maximum of the PSF along one axis through its centre voxel, by linear
// interpolation of the half-maximum crossings [µm].
double fwhm_along(const Volume& psf, int axis) {
  const Vec3i c = psf.dims() / 2;
  const double peak = psf(c.x(), c.y(), c.z());
  const auto value = [&](int offset) {
    Vec3i p = c;
    p[axis] += offset;
    if (p[axis] < 0 || p[axis] >= psf.dims()[axis]) return 0.0;
    return static_cast<double>(psf(p.x(), p.y(), p.z()));
  };
  double width = 0.0;
  for (int side : {-1, 1}) {
    int m = 0;
    while (value(side * (m + 1)) >= 0.5 * peak) ++m;
    const double a = value(side * m), b = value(side * (m + 1));
    width += m + (a - 0.5 * peak) / (a - b);
  }
  return width * psf.voxel_size_um()[axis];
}

TEST(PsfModels, EveryModelSumsToOneAndIsCentred) {
  for (PsfModel model : {PsfModel::gaussian, PsfModel::born_wolf}) {
    for (bool confocal : {false, true}) {
      PsfSpec spec;
      spec.model = model;
      spec.confocal = confocal;
      PsfSampling sampling;
      sampling.voxel_size_um = Vec3(0.063, 0.063, 0.125);
      const Volume psf = make_psf(spec, sampling);
      EXPECT_NEAR(volume_sum(psf), 1.0, 1e-5);
      EXPECT_EQ(psf.nx() % 2, 1);
      EXPECT_EQ(psf.nz() % 2, 1);
      const Vec3i c = psf.dims() / 2;
      EXPECT_EQ(psf(c.x(), c.y(), c.z()), volume_max(psf));
      // Mirror symmetric: a centred PSF shifts nothing.
      EXPECT_NEAR(psf(c.x() + 2, c.y(), c.z() + 1), psf(c.x() - 2, c.y(), c.z() - 1), 1e-7);
      // The support ends where the PSF falls below the cutoff: the face centres of the box are
      // above it or the box could shrink; every face carries a value at or above the level.
      const double level = kDefaultPsfCutoff * volume_max(psf);
      double face_max = 0.0;
      for (int k = 0; k < psf.nz(); ++k) {
        for (int j = 0; j < psf.ny(); ++j) face_max = std::max(face_max, double(psf(0, j, k)));
      }
      EXPECT_GE(face_max, level * (1 - 1e-6));
    }
  }
}

TEST(PsfModels, MaxHalfExtentBoundsTheSupport) {
  PsfSpec spec;
  PsfSampling sampling;
  sampling.voxel_size_um = Vec3(0.063, 0.063, 0.125);
  sampling.max_half_extent_um = Vec3(0.2, 0.2, 0.25);
  const Volume psf = make_psf(spec, sampling);
  EXPECT_EQ(psf.dims(), Vec3i(7, 7, 5));
  EXPECT_NEAR(volume_sum(psf), 1.0, 1e-6);
}

TEST(GaussianPsf, SampledFwhmMatchesTheFormula) {
  for (bool confocal : {false, true}) {
    PsfSpec spec;
    spec.confocal = confocal;
    const GaussianPsfWidths w = gaussian_psf_widths(spec);
    // Voxels of σ / 6 so that sampling does not blur the measurement.
    const Vec3 voxel(w.sigma_lateral_um / 6, w.sigma_lateral_um / 5, w.sigma_axial_um / 6);
    const Volume psf = gaussian_psf(w, voxel, Vec3::Constant(1e9), kDefaultPsfCutoff);
    EXPECT_NEAR(fwhm_along(psf, 0), kFwhmPerSigma * w.sigma_lateral_um, 0.005 * w.sigma_lateral_um);
    EXPECT_NEAR(fwhm_along(psf, 1), kFwhmPerSigma * w.sigma_lateral_um, 0.005 * w.sigma_lateral_um);
    EXPECT_NEAR(fwhm_along(psf, 2), kFwhmPerSigma * w.sigma_axial_um, 0.005 * w.sigma_axial_um);
    EXPECT_NEAR(volume_sum(psf), 1.0, 1e-5);
  }
}

TEST(GaussianPsf, WidefieldParaxialClosedForms) {
  // σ_r = √2 / (k NA), σ_z = 2√6 n / (k NA²), k = 2π / λ.
  const PsfSpec spec = widefield(0.5, 1.0);
  const GaussianPsfWidths w = gaussian_psf_widths_paraxial(spec);
  const double k = 2 * std::numbers::pi / spec.emission_wavelength_um;
  EXPECT_NEAR(w.sigma_lateral_um, std::sqrt(2.0) / (k * 0.5), 1e-12);
  EXPECT_NEAR(w.sigma_axial_um, 2 * std::sqrt(6.0) / (k * 0.25), 1e-12);
}

TEST(GaussianPsf, NonparaxialTendsToParaxialAtLowAperture) {
  for (double na : {0.05, 0.1}) {
    const GaussianPsfWidths a = gaussian_psf_widths(widefield(na, 1.0));
    const GaussianPsfWidths p = gaussian_psf_widths_paraxial(widefield(na, 1.0));
    EXPECT_NEAR(a.sigma_lateral_um / p.sigma_lateral_um, 1.0, na * na);
    EXPECT_NEAR(a.sigma_axial_um / p.sigma_axial_um, 1.0, na * na);
  }
  // At NA 1.2 in water the paraxial widths are too large (the point of the nonparaxial model).
  const GaussianPsfWidths a = gaussian_psf_widths(widefield());
  const GaussianPsfWidths p = gaussian_psf_widths_paraxial(widefield());
  EXPECT_LT(a.sigma_lateral_um, p.sigma_lateral_um);
  EXPECT_LT(a.sigma_axial_um, p.sigma_axial_um);
}

TEST(GaussianPsf, ConfocalPinholeLimits) {
  PsfSpec spec;
  spec.confocal = true;
  const GaussianPsfWidths em = gaussian_psf_widths(widefield());
  PsfSpec ex_only = widefield();
  ex_only.emission_wavelength_um = spec.excitation_wavelength_um;
  const GaussianPsfWidths ex = gaussian_psf_widths(ex_only);
  // A closed pinhole: the product of the excitation and emission Gaussians.
  spec.pinhole_airy_units = 1e-4;
  GaussianPsfWidths w = gaussian_psf_widths(spec);
  const double product = 1.0 / std::sqrt(1.0 / (ex.sigma_lateral_um * ex.sigma_lateral_um) +
                                         1.0 / (em.sigma_lateral_um * em.sigma_lateral_um));
  EXPECT_NEAR(w.sigma_lateral_um, product, 1e-6 * product);
  // A wide open pinhole: the excitation alone laterally.
  spec.pinhole_airy_units = 50.0;
  w = gaussian_psf_widths(spec);
  EXPECT_NEAR(w.sigma_lateral_um, ex.sigma_lateral_um, 1e-9);
  // The width grows with the pinhole.
  double previous = 0.0;
  for (double au : {0.25, 0.5, 1.0, 2.0, 4.0}) {
    spec.pinhole_airy_units = au;
    const double s = gaussian_psf_widths(spec).sigma_lateral_um;
    EXPECT_GT(s, previous);
    previous = s;
  }
  // Paraxial confocal, closed pinhole: the product of the paraxial Gaussians.
  spec.pinhole_airy_units = 0.05;
  const GaussianPsfWidths pc = gaussian_psf_widths_paraxial(spec);
  const double kex = 2 * std::numbers::pi / spec.excitation_wavelength_um;
  const double kem = 2 * std::numbers::pi / spec.emission_wavelength_um;
  const double na = spec.numerical_aperture;
  EXPECT_NEAR(pc.sigma_lateral_um, std::sqrt(2.0 / (na * na * (kex * kex + kem * kem))),
              2e-3 * pc.sigma_lateral_um);
}

TEST(GaussianPsf, RejectsImpossibleOptics) {
  PsfSpec spec = widefield(1.4, 1.33);
  EXPECT_THROW(gaussian_psf_widths(spec), InputError);
  spec = PsfSpec{};
  spec.pinhole_airy_units = 0.0;
  EXPECT_THROW(gaussian_psf_widths(spec), InputError);
}

TEST(BornWolfPsf, AiryPatternInFocus) {
  const double lambda = 0.51, na = 1.2, n = 1.33;
  const double k = 2 * std::numbers::pi / lambda;
  // [2 J1(v) / v]² with v = k NA r.
  for (double r : {0.05, 0.1, 0.2, 0.3, 0.45}) {
    const double v = k * na * r;
    const double airy = std::pow(2 * std::cyl_bessel_j(1.0, v) / v, 2);
    EXPECT_NEAR(born_wolf_intensity(r, 0.0, lambda, na, n), airy, 1e-9);
  }
  // First dark ring at 0.61 λ / NA.
  EXPECT_NEAR(born_wolf_intensity(3.8317059702075125 / (k * na), 0.0, lambda, na, n), 0.0, 1e-12);
}

TEST(BornWolfPsf, OnAxisSincAndFirstZero) {
  const double lambda = 0.51, na = 1.2, n = 1.33;
  const double k = 2 * std::numbers::pi / lambda;
  for (double z : {0.1, 0.3, 0.7, 1.5}) {
    const double q = k * na * na * z / n / 4.0;  // u / 4
    EXPECT_NEAR(born_wolf_intensity(0.0, z, lambda, na, n), std::pow(std::sin(q) / q, 2), 1e-9);
    EXPECT_NEAR(born_wolf_intensity(0.0, -z, lambda, na, n), std::pow(std::sin(q) / q, 2), 1e-9);
  }
  EXPECT_NEAR(born_wolf_intensity(0.0, 2 * n * lambda / (na * na), lambda, na, n), 0.0, 1e-12);
}

TEST(BornWolfPsf, CurvatureAtFocusMatchesTheParaxialGaussian) {
  // Zhang et al.'s paraxial widefield σ's are those of the Gaussian that osculates the
  // Born–Wolf intensity at the focus: I ≈ 1 − r² / 2σ_r², I ≈ 1 − z² / 2σ_z².
  const PsfSpec spec = widefield();
  const GaussianPsfWidths g = gaussian_psf_widths_paraxial(spec);
  const double h = 1e-3;
  const auto intensity = [&](double r, double z) {
    return born_wolf_intensity(r, z, spec.emission_wavelength_um, spec.numerical_aperture,
                               spec.immersion_index);
  };
  const double lateral = (1.0 - intensity(h, 0.0)) / (h * h);
  const double axial = (1.0 - intensity(0.0, h)) / (h * h);
  EXPECT_NEAR(1.0 / std::sqrt(2.0 * lateral), g.sigma_lateral_um, 1e-4 * g.sigma_lateral_um);
  EXPECT_NEAR(1.0 / std::sqrt(2.0 * axial), g.sigma_axial_um, 1e-4 * g.sigma_axial_um);
}

TEST(BornWolfPsf, SampledWidefieldFwhm) {
  // FWHM of the Airy disk: 0.5145 λ / NA.
  PsfSpec spec = widefield();
  spec.model = PsfModel::born_wolf;
  PsfSampling sampling;
  sampling.voxel_size_um = Vec3(0.01, 0.01, 0.05);
  sampling.max_half_extent_um = Vec3(0.5, 0.5, 0.2);
  const Volume psf = make_psf(spec, sampling);
  const double expected = 0.5144938 * spec.emission_wavelength_um / spec.numerical_aperture;
  EXPECT_NEAR(fwhm_along(psf, 0), expected, 0.005 * expected);
  EXPECT_NEAR(fwhm_along(psf, 1), expected, 0.005 * expected);
}

TEST(BornWolfPsf, ConfocalPinholeLimits) {
  PsfSpec spec;
  spec.model = PsfModel::born_wolf;
  PsfSampling sampling;
  sampling.voxel_size_um = Vec3(0.02, 0.02, 0.1);
  sampling.max_half_extent_um = Vec3(0.6, 0.6, 1.0);
  sampling.cutoff = 1e-6;
  const auto profile_ratio = [&](const Volume& psf, int i, int k) {
    const Vec3i c = psf.dims() / 2;
    return psf(c.x() + i, c.y(), c.z() + k) / psf(c.x(), c.y(), c.z());
  };
  const auto bw = [&](double r, double z, double lambda) {
    return born_wolf_intensity(r, z, lambda, spec.numerical_aperture, spec.immersion_index);
  };
  // A small pinhole: excitation × emission.
  spec.pinhole_airy_units = 0.02;
  Volume psf = make_psf(spec, sampling);
  for (auto [i, k] : {std::pair{3, 0}, std::pair{6, 0}, std::pair{0, 3}, std::pair{4, 2}}) {
    const double r = i * 0.02, z = k * 0.1;
    const double expected =
        bw(r, z, spec.excitation_wavelength_um) * bw(r, z, spec.emission_wavelength_um);
    EXPECT_NEAR(profile_ratio(psf, i, k), expected, 2e-3) << i << " " << k;
  }
  // A wide pinhole: the excitation PSF alone near the focus.
  spec.pinhole_airy_units = 8.0;
  psf = make_psf(spec, sampling);
  for (auto [i, k] : {std::pair{3, 0}, std::pair{6, 0}, std::pair{0, 2}}) {
    const double expected = bw(i * 0.02, k * 0.1, spec.excitation_wavelength_um);
    EXPECT_NEAR(profile_ratio(psf, i, k), expected, 0.02) << i << " " << k;
  }
  // 1 AU is narrower than widefield and wider than the closed pinhole.
  spec.pinhole_airy_units = 1.0;
  const double one_au = fwhm_along(make_psf(spec, sampling), 0);
  spec.pinhole_airy_units = 0.02;
  const double closed = fwhm_along(make_psf(spec, sampling), 0);
  PsfSpec wide = widefield();
  wide.model = PsfModel::born_wolf;
  const double widefield_fwhm = fwhm_along(make_psf(wide, sampling), 0);
  EXPECT_LT(closed, one_au);
  EXPECT_LT(one_au, widefield_fwhm);
}

}  // namespace
}  // namespace filosim
