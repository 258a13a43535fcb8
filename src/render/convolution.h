#pragma once
// Linear 3D convolution with a fixed kernel (the PSF) by FFTW real-to-complex transforms in
// single precision, for many volumes of one size (every frame of a run).
//
// - Zero padding: the volume is embedded in a box of at least dims + kernel half-width per axis
//   (rounded up to a size of factors 2, 3, 5, 7), which is exactly what keeps the circular
//   convolution of the FFT from wrapping one border's signal onto the opposite border; the
//   result equals the direct linear convolution with zero outside the volume.
// - Plans are made once per convolver and the kernel's transform once.
// - Reproducible: plans use FFTW_ESTIMATE (FFTW_MEASURE picks plans by timing, so two runs could
//   differ in the last bit) and are always made for the same number of FFTW jobs whatever the
//   thread count; FFTW's parallel loops are run by oneTBB (fftwf_threads_set_callback), so
//   tbb::global_control limits them like every other loop and the bytes of the result do not
//   depend on the number of threads.
#include <memory>

#include "common/types.h"
#include "render/volume.h"

namespace filosim {

enum class FftPlanning {
  estimate,  ///< the default: reproducible
  measure,   ///< FFTW_MEASURE, for benchmarks only: plans chosen by timing are not reproducible
};

class FftConvolver {
 public:
  /// Plans for volumes of `volume_dims` (> 0) and transforms `kernel` (odd or even dims, its
  /// centre at voxel dims / 2, which is the PSF convention of psf_support.h).
  FftConvolver(const Vec3i& volume_dims, const Volume& kernel,
               FftPlanning planning = FftPlanning::estimate);
  ~FftConvolver();
  FftConvolver(const FftConvolver&) = delete;
  FftConvolver& operator=(const FftConvolver&) = delete;

  /// volume ← volume ⊛ kernel: out(x) = Σ_m in(x − (m − c)) kernel(m), with in = 0 outside
  /// the volume and c the kernel's centre. volume.dims() must be the planned dims.
  void convolve(Volume& volume);
  /// The same from `in` into `out` (given in's grid; storage reused when it has in's dims).
  void convolve(const Volume& in, Volume& out);

  const Vec3i& volume_dims() const { return volume_dims_; }
  /// The FFT box (what one transform costs is set by this size).
  const Vec3i& padded_dims() const { return padded_dims_; }
  /// Seconds spent making the two plans.
  double planning_seconds() const { return planning_seconds_; }

  /// The smallest n' >= n (even if asked) of the form 2ᵃ·o with o = 3ᵇ5ᶜ7ᵈ <= kMaxOddPart and
  /// d <= 1: the sizes FFTW transforms fast. Measured here (single-thread CPU time of an r2c +
  /// c2r pair, 672×560×144 = 0.0084 s per million voxels): a 150 = 2·75 axis costs 0.0104,
  /// 160 = 2⁵·5 0.0088, 567 = 3⁴·7 or 700 = 2²·175 up to 0.0155 — more than their extra voxels
  /// save; an odd x (the r2c axis) more still.
  static int fast_size(int n, bool even = false);
  static constexpr int kMaxOddPart = 45;
  /// FFTW jobs every plan is made for (independent of the thread count, see above).
  static constexpr int kFftJobs = 16;

 private:
  struct Plans;
  void load_volume(const Volume& volume);
  void store_volume(Volume& volume) const;

  Vec3i volume_dims_;
  Vec3i padded_dims_;
  double planning_seconds_ = 0.0;
  std::unique_ptr<Plans> plans_;
};

}  // namespace filosim
