#pragma once
// The camera integrates: each output voxel collects the signal of the phantom voxels it covers
// (microscope.oversampling of them per axis), so the output value is the sum over the block.
#include "common/types.h"
#include "render/volume.h"

namespace filosim {

/// out(I, J, K) = Σ_{a < o_x, b < o_y, c < o_z} fine(I o_x + a, J o_y + b, K o_z + c), summed in
/// double in a fixed order. fine.dims() must be a multiple of `oversampling` (>= 1) per axis;
/// `out` gets dims fine.dims() / oversampling, voxel size × oversampling and the same origin
/// (its storage is reused when it already has that size).
void integrate_over_output_voxels(const Volume& fine, const Vec3i& oversampling, Volume& out);

inline Volume integrate_over_output_voxels(const Volume& fine, const Vec3i& oversampling) {
  Volume out;
  integrate_over_output_voxels(fine, oversampling, out);
  return out;
}

}  // namespace filosim
