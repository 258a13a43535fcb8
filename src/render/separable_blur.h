#pragma once
// Blur by a separable PSF (separable_kernel.h) fused with the camera's sum along z.
//
// The microscope blurs the phantom, multiplies it by an illumination field that depends on x
// and y only, and sums each block of o_z fine planes into one output plane. The axial blur and
// the axial sum therefore commute with the illumination and fuse into one 1D filter, the
// box of o_z ⊛ g_z, evaluated only at every o_z-th plane (o_z times fewer outputs); the two
// lateral 1D passes then run on the z-reduced volume. What is left for the camera is the
// lateral sum of o_x × o_y blocks. The result is the same linear convolution as FftConvolver's
// (zero outside the volume, the kernel's centre at dims / 2) followed by the axial sum of
// integrate_over_output_voxels, up to float rounding, at a fraction of the cost of two 3D FFTs
// of the padded phantom (docs/performance.md, "Optics").
//
// Every output value sums its taps in one fixed order, and the passes are parallel over rows
// only, so the bytes of the result do not depend on the number of threads.
#include <vector>

#include "common/types.h"
#include "render/separable_kernel.h"
#include "render/volume.h"

namespace filosim {

class SeparableBlur {
 public:
  /// For volumes of `volume_dims` (> 0, nz a multiple of `z_block` >= 1), blurred by the kernel
  /// whose factors are `kernel` (any lengths, also longer than the volume).
  SeparableBlur(const Vec3i& volume_dims, const SeparableKernel& kernel, int z_block);

  /// out(i, j, K) = Σ_{c < z_block} (in ⊛ kernel)(i, j, K · z_block + c), with
  /// (in ⊛ kernel)(x) = Σ_m in(x − (m − centre)) kernel(m) and in = 0 outside the volume.
  /// in.dims() must be the planned dims; out gets dims (nx, ny, nz / z_block), voxel size
  /// (v_x, v_y, v_z · z_block) and in's origin (its storage is reused when it has that size).
  void blur_and_sum_z(const Volume& in, Volume& out);

  const Vec3i& volume_dims() const { return volume_dims_; }
  int z_block() const { return z_block_; }

  /// Multiply-adds per voxel of the input volume: (L_z + z_block − 1) / z_block for the axial
  /// pass, (L_x + L_y) / z_block for the lateral ones, L being the factors' lengths.
  static double taps_per_voxel(const SeparableKernel& kernel, int z_block);
  /// Above this many taps per voxel the FFT is the cheaper blur. Measured on the paper's
  /// phantom (672 × 550 × 144, z block 8, 2 cores): at 61 taps per voxel the passes still take
  /// a quarter of the FFT convolution's time, at 5 (the paper's PSF) a seventeenth.
  static constexpr double kFftCheaperAboveTaps = 128.0;

  /// One 1D pass: out[n] = Σ_q taps[q] · in[n · stride + offset + q], in = 0 outside.
  struct Pass {
    std::vector<float> taps;
    int stride = 1;
    int offset = 0;
  };

 private:
  Vec3i volume_dims_;
  int z_block_;
  Pass x_, y_, z_;
  Volume z_reduced_;  // after the axial pass, reused across frames
};

}  // namespace filosim
