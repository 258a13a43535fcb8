#pragma once
// The PSF of the scene's optics on the phantom grid (phantom voxel = output voxel /
// oversampling), by psf.model: "gaussian" (psf_gaussian.h), "born-wolf" (psf_born_wolf.h) or
// "file" (psf_file.h). Always centred (odd dims, focus at dims / 2) and of unit sum.
#include <limits>

#include "common/types.h"
#include "render/psf_support.h"
#include "render/volume.h"
#include "scene/scene.h"

namespace filosim {

struct PsfSampling {
  Vec3 voxel_size_um = Vec3::Ones();  ///< the phantom grid's voxel size [µm], > 0
  /// The support never reaches farther from the focus than this [µm] (the phantom's extent is
  /// a natural bound: a wider PSF changes nothing but the cost).
  Vec3 max_half_extent_um = Vec3::Constant(std::numeric_limits<double>::infinity());
  double cutoff = kDefaultPsfCutoff;  ///< support ends below cutoff × peak, in (0, 1)
};

/// The PSF of `spec`. `measured` is the stack read from psf.file (with psf.voxel_size as its
/// voxel size) for model "file", ignored otherwise. Throws InputError for bad optics or a
/// missing measured PSF.
Volume make_psf(const PsfSpec& spec, const PsfSampling& sampling, const Volume* measured = nullptr);

}  // namespace filosim
