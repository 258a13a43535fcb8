#pragma once
// Gaussian PSF: B. Zhang, J. Zerubia, J.-C. Olivo-Marin, "Gaussian approximations of
// fluorescence microscope point-spread function models", Applied Optics 46 (2007) 1819–1829.
//
// The model uses their nonparaxial approximations (the objective's half-angle α = asin(NA/n)
// is 64° at NA 1.2 in water, far from paraxial):
//   widefield (WFFM), with k = 2π n / λ_em and c = cos α:
//     σ_r = 1 / (k √[(4 − 7c^{3/2} + 3c^{7/2}) / (7 (1 − c^{3/2}))])
//     σ_z = 5√7 (1 − c^{3/2}) / (k √[6 (4c⁵ − 25c^{7/2} + 42c^{5/2} − 25c^{3/2} + 4)])
//   confocal (LSCM), pinhole radius r: σ_ex, σ_em from the widefield formulas at λ_ex, λ_em,
//     e = 2 σ_r,em⁴ (exp(r² / (2 σ_r,em²)) − 1),
//     σ_r² = σ_r,ex² e / (e + r² σ_r,ex²),   σ_z = σ_z,ex σ_z,em / √(σ_z,ex² + σ_z,em²).
// The paraxial (L∞-optimal) formulas are provided too, for comparison and tests:
//   widefield: σ_r = √2 / (k_em NA), σ_z = 2√6 n / (k_em NA²), with k = 2π / λ;
//   confocal: their Bessel expressions in c1 = k_ex r NA, c2 = k_em r NA.
#include "common/types.h"
#include "render/volume.h"
#include "scene/scene.h"

namespace filosim {

/// Standard deviations of a 3D Gaussian PSF exp(−(x² + y²) / 2σ_r² − z² / 2σ_z²).
struct GaussianPsfWidths {
  double sigma_lateral_um = 0.0;  ///< σ_r [µm]
  double sigma_axial_um = 0.0;    ///< σ_z [µm]
};

/// Zhang et al.'s nonparaxial widths for `spec` (widefield, or confocal with its pinhole).
GaussianPsfWidths gaussian_psf_widths(const PsfSpec& spec);
/// Zhang et al.'s paraxial widths for `spec`.
GaussianPsfWidths gaussian_psf_widths_paraxial(const PsfSpec& spec);

/// The Gaussian of `widths` sampled at the voxel centres of a centred grid, cut where it falls
/// below `cutoff` × peak (and within `max_half_extent_um` of the focus), unit sum.
Volume gaussian_psf(const GaussianPsfWidths& widths, const Vec3& voxel_size_um,
                    const Vec3& max_half_extent_um, double cutoff);

}  // namespace filosim
