#pragma once
// A 3D kernel that is the outer product of three 1D factors, K(i, j, k) = g_x(i) g_y(j) g_z(k):
// the Gaussian PSF (psf_gaussian.h) is one, a lateral Gaussian times an axial one cropped to a
// box, and a separable kernel blurs by three 1D passes instead of two 3D FFTs
// (separable_blur.h). Born–Wolf and measured PSFs are not separable and keep the FFT.
#include <optional>
#include <vector>

#include "render/volume.h"

namespace filosim {

/// Largest |K − g_x ⊗ g_y ⊗ g_z| accepted, as a fraction of K's peak. A float PSF that is a
/// product in exact arithmetic (the Gaussian: one exp, rounded to float, scaled to unit sum and
/// rounded again) misses its factors' product by a few 1e-7 of the peak; a Born–Wolf PSF by
/// tens of percent.
inline constexpr double kSeparableTolerance = 1e-6;

struct SeparableKernel {
  /// The factors along x, y, z (lengths = the kernel's dims, centres at length / 2), so that
  /// K(i, j, k) = x[i] · y[j] · z[k]. x and y have unit sum; z carries the kernel's sum.
  std::vector<double> x, y, z;
};

/// The factors of `kernel` (non-empty, values >= 0 with a positive sum) when it is separable
/// within `tolerance` × its peak at every voxel; std::nullopt otherwise.
std::optional<SeparableKernel> separate_kernel(const Volume& kernel,
                                               double tolerance = kSeparableTolerance);

}  // namespace filosim
