#include "render/psf.h"

#include "common/error.h"
#include "render/psf_born_wolf.h"
#include "render/psf_file.h"
#include "render/psf_gaussian.h"

namespace filosim {

Volume make_psf(const PsfSpec& spec, const PsfSampling& sampling, const Volume* measured) {
  switch (spec.model) {
    case PsfModel::gaussian:
      return gaussian_psf(gaussian_psf_widths(spec), sampling.voxel_size_um,
                          sampling.max_half_extent_um, sampling.cutoff);
    case PsfModel::born_wolf:
      return born_wolf_psf(spec, sampling.voxel_size_um, sampling.max_half_extent_um,
                           sampling.cutoff);
    case PsfModel::file:
      if (measured == nullptr) {
        throw InputError(SourceLocation{"", 0, 0, "microscope.psf.file"},
                         "psf.model = \"file\" needs the measured PSF stack");
      }
      return resample_measured_psf(*measured, sampling.voxel_size_um, sampling.max_half_extent_um,
                                   sampling.cutoff);
  }
  throw InputError(SourceLocation{"", 0, 0, "microscope.psf.model"}, "unknown PSF model");
}

}  // namespace filosim
