// libFuzzer target: a measured PSF file as a run reads it (psf.model = "file"): the TIFF stack
// (io/tiff_reader.cpp) resampled onto a phantom grid (render/psf_file.cpp).
#include <algorithm>

#include "common/error.h"
#include "fuzz_input.h"
#include "io/tiff.h"
#include "render/psf_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const filosim::TiffStack stack =
        filosim::read_tiff_stack(filosim::fuzz::input_file(data, size, ".tif"));
    filosim::Volume measured(stack.dims,
                             stack.voxel_size_um.value_or(filosim::Vec3(0.1, 0.1, 0.2)));
    std::copy(stack.values.begin(), stack.values.end(), measured.data());
    filosim::resample_measured_psf(measured, filosim::Vec3(0.2, 0.2, 0.4),
                                   filosim::Vec3(2.0, 2.0, 4.0), 1e-3);
  } catch (const filosim::InputError&) {
  }
  return 0;
}
