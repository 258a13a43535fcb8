#pragma once
// A measured PSF (psf.model = "file": a 3D stack of a sub-resolution bead, with its own voxel
// size psf.voxel_size) resampled onto the phantom grid.
#include "common/types.h"
#include "render/volume.h"

namespace filosim {

/// Resamples `measured` (its voxel_size_um() is the stack's voxel size) onto a centred grid of
/// `voxel_size_um`:
/// - negative values (background-subtracted noise) are set to 0;
/// - the focus is the intensity-weighted centroid of the voxels at or above half the peak, so a
///   bead that is not centred in its stack introduces no shift into the image;
/// - each target voxel gets the mean of the trilinear interpolant of the stack over the voxel
///   (sub-sampled at least twice per stack voxel, so downsampling does not alias), 0 outside;
/// - the result is cut where it falls below `cutoff` × peak, within `max_half_extent_um`, and
///   normalised to unit sum.
/// Throws InputError if the stack is empty or has no positive value.
Volume resample_measured_psf(const Volume& measured, const Vec3& voxel_size_um,
                             const Vec3& max_half_extent_um, double cutoff);

}  // namespace filosim
