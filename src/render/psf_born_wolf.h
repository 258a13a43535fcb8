#pragma once
// Born–Wolf PSF: the scalar, paraxial diffraction integral of an aberration-free objective
// (M. Born, E. Wolf, Principles of Optics, §8.8), evaluated numerically:
//   I(u, v) = | 2 ∫₀¹ J₀(v ρ) exp(−i u ρ² / 2) ρ dρ |²,   v = k NA r,  u = k NA² z / n,
// k = 2π / λ, normalised to I(0, 0) = 1 (the Airy pattern in focus, sinc²(u / 4) on the axis).
//
// Confocal: the excitation PSF (λ_ex) times the emission PSF (λ_em) convolved in each z plane
// with the pinhole disc back-projected to the object (radius pinhole_radius_um: psf.pinhole Airy
// units of diameter 1.22 λ_em / NA),
//   I_conf(r, z) = I_ex(r, z) · ∫_{|s| < R} I_em(|r − s|, z) d²s     (T. Wilson's model),
// i.e. incoherent detection through a finite pinhole, scalar and paraxial for both beams, no
// polarisation, no aberrations, uniform pupil filling.
#include "common/types.h"
#include "render/volume.h"
#include "scene/scene.h"

namespace filosim {

/// I(r, z) of a widefield objective at `wavelength_um`, 1 at the focus.
double born_wolf_intensity(double r_um, double z_um, double wavelength_um,
                           double numerical_aperture, double immersion_index);

/// The Born–Wolf PSF of `spec` (widefield or confocal) sampled at the voxel centres of a
/// centred grid, evaluated within `max_half_extent_um` of the focus and at most 12 Gaussian σ
/// of the same optics (gaussian_psf_widths), cut where it falls below `cutoff` × peak, unit sum.
Volume born_wolf_psf(const PsfSpec& spec, const Vec3& voxel_size_um, const Vec3& max_half_extent_um,
                     double cutoff);

}  // namespace filosim
