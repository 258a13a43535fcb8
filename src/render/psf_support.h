#pragma once
// What every PSF model shares: checks of the optics, the pinhole in object space, the centred
// sampling grid, and the cut to the support with normalisation to unit sum.
//
// A PSF is a Volume with odd dims whose centre voxel (dims / 2 per axis) is the focus; its
// origin is placed so that the centre voxel's centre is the world origin. Convolution with it
// does not shift the image.
#include "common/types.h"
#include "render/volume.h"
#include "scene/scene.h"

namespace filosim {

/// A PSF's support ends where it falls below this fraction of its peak (per axis, as a box).
inline constexpr double kDefaultPsfCutoff = 1e-3;

/// Throws InputError (key paths microscope.psf.*) unless NA > 0, n > NA, the wavelengths are
/// > 0 and, for confocal models, the pinhole is > 0 Airy units.
void check_psf_optics(const PsfSpec& spec);

/// Radius of the confocal pinhole back-projected to the object [µm]: psf.pinhole Airy units,
/// one Airy unit being the Airy disk's diameter 1.22 λ_em / NA at the emission wavelength.
double pinhole_radius_um(const PsfSpec& spec);

/// An all-zero PSF grid of (2 h + 1) voxels per axis with its centre voxel at the origin.
Volume centred_psf_grid(const Vec3i& half_extent_voxels, const Vec3& voxel_size_um);

/// Half extent in voxels that covers `half_extent_um` per axis, at most `max_half_extent_um`
/// (both >= 0) and at least 0.
Vec3i psf_half_extent_voxels(const Vec3& half_extent_um, const Vec3& max_half_extent_um,
                             const Vec3& voxel_size_um);

/// Crops a centred PSF (odd dims) to the smallest box, symmetric about its centre, that holds
/// every voxel >= cutoff × peak, and scales it to unit sum. Throws NumericalError if a value is
/// negative or not finite, or if the sum is not > 0.
Volume crop_and_normalise_psf(const Volume& psf, double cutoff);

}  // namespace filosim
