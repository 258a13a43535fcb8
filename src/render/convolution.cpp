#include "render/convolution.h"

#include <fftw3.h>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <new>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "common/stopwatch.h"

namespace filosim {
namespace {

// FFTW calls this for each parallel loop of a threaded plan: its jobs run as oneTBB tasks.
void tbb_parallel_loop(void* (*work)(char*), char* job_data, std::size_t job_size, int jobs,
                       void* /*unused*/) {
  tbb::parallel_for(0, jobs,
                    [&](int n) { work(job_data + job_size * static_cast<std::size_t>(n)); });
}

std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

void init_fftw_threads() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (fftwf_init_threads() == 0) throw std::runtime_error("fftwf_init_threads failed");
    fftwf_threads_set_callback(tbb_parallel_loop, nullptr);
  });
}

// f(first, last) over [0, n) in chunks, in parallel; elementwise work, so the result does not
// depend on how the range is split.
template <class F>
void parallel_chunks(std::size_t n, F&& f) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, std::size_t{1} << 16),
                    [&](const tbb::blocked_range<std::size_t>& r) { f(r.begin(), r.end()); });
}

struct FftwFree {
  void operator()(void* p) const { fftwf_free(p); }
};

}  // namespace

// Single in-place buffer: rows of 2 (px / 2 + 1) floats, which hold px reals before the forward
// transform and px / 2 + 1 complex values after it.
struct FftConvolver::Plans {
  std::unique_ptr<float, FftwFree> buffer;
  std::unique_ptr<fftwf_complex, FftwFree> kernel_spectrum;  // already scaled by 1 / N
  std::size_t row_floats = 0;
  std::size_t complex_count = 0;
  fftwf_plan forward = nullptr;
  fftwf_plan backward = nullptr;
  ~Plans() {
    std::lock_guard lock(planner_mutex());
    if (forward) fftwf_destroy_plan(forward);
    if (backward) fftwf_destroy_plan(backward);
  }
};

int FftConvolver::fast_size(int n, bool even) {
  for (int m = std::max(n, 1);; ++m) {
    if (even && m % 2 != 0) continue;
    int odd = m;
    while (odd % 2 == 0) odd /= 2;
    if (odd > kMaxOddPart) continue;
    int r = odd, sevens = 0;
    for (int p : {3, 5}) {
      while (r % p == 0) r /= p;
    }
    while (r % 7 == 0) {
      r /= 7;
      ++sevens;
    }
    if (r == 1 && sevens <= 1) return m;
  }
}

FftConvolver::FftConvolver(const Vec3i& volume_dims, const Volume& kernel, FftPlanning planning)
    : volume_dims_(volume_dims), plans_(std::make_unique<Plans>()) {
  if (!(volume_dims.minCoeff() > 0) || kernel.empty()) {
    throw std::invalid_argument("FftConvolver: empty volume or kernel");
  }
  init_fftw_threads();
  const Vec3i centre = kernel.dims() / 2;
  for (int a = 0; a < 3; ++a) {
    // See the header: dims + the kernel's reach on its longer side keeps the borders apart.
    const int reach = std::max(centre[a], kernel.dims()[a] - 1 - centre[a]);
    padded_dims_[a] = fast_size(volume_dims[a] + reach, a == 0);
  }
  const std::size_t px = static_cast<std::size_t>(padded_dims_.x());
  const std::size_t rows = static_cast<std::size_t>(padded_dims_.y()) * padded_dims_.z();
  plans_->row_floats = 2 * (px / 2 + 1);
  plans_->complex_count = (px / 2 + 1) * rows;
  plans_->buffer.reset(fftwf_alloc_real(plans_->row_floats * rows));
  plans_->kernel_spectrum.reset(fftwf_alloc_complex(plans_->complex_count));
  if (!plans_->buffer || !plans_->kernel_spectrum) throw std::bad_alloc();

  const unsigned flags = planning == FftPlanning::measure ? FFTW_MEASURE : FFTW_ESTIMATE;
  {
    Stopwatch clock;
    std::lock_guard lock(planner_mutex());
    fftwf_plan_with_nthreads(kFftJobs);
    float* real = plans_->buffer.get();
    auto* cplx = reinterpret_cast<fftwf_complex*>(real);
    plans_->forward = fftwf_plan_dft_r2c_3d(padded_dims_.z(), padded_dims_.y(), padded_dims_.x(),
                                            real, cplx, flags);
    plans_->backward = fftwf_plan_dft_c2r_3d(padded_dims_.z(), padded_dims_.y(), padded_dims_.x(),
                                             cplx, real, flags);
    planning_seconds_ = clock.seconds();
  }
  if (!plans_->forward || !plans_->backward) throw std::runtime_error("FFTW planning failed");

  // The kernel placed circularly with its centre at index 0, then transformed once. (Taps that
  // share a circular index when the kernel is longer than the box never both reach the volume;
  // summing them is the circular convolution's own rule.)
  float* buf = plans_->buffer.get();
  // In parallel: the first touch of fresh pages is what costs here (page faults run at a few
  // hundred MB/s on this machine), and each frame reuses these buffers.
  parallel_chunks(plans_->row_floats * rows,
                  [&](std::size_t a, std::size_t b) { std::fill(buf + a, buf + b, 0.0f); });
  for (int k = 0; k < kernel.nz(); ++k) {
    const std::size_t z =
        static_cast<std::size_t>((k - centre.z() + padded_dims_.z()) % padded_dims_.z());
    for (int j = 0; j < kernel.ny(); ++j) {
      const std::size_t y =
          static_cast<std::size_t>((j - centre.y() + padded_dims_.y()) % padded_dims_.y());
      float* row = buf + (z * padded_dims_.y() + y) * plans_->row_floats;
      for (int i = 0; i < kernel.nx(); ++i) {
        row[(i - centre.x() + padded_dims_.x()) % padded_dims_.x()] += kernel(i, j, k);
      }
    }
  }
  fftwf_execute(plans_->forward);
  const double scale = 1.0 / (static_cast<double>(px) * static_cast<double>(rows));
  float* out = reinterpret_cast<float*>(plans_->kernel_spectrum.get());
  parallel_chunks(2 * plans_->complex_count, [&](std::size_t a, std::size_t b) {
    for (std::size_t n = a; n < b; ++n) out[n] = static_cast<float>(buf[n] * scale);
  });
}

FftConvolver::~FftConvolver() = default;

void FftConvolver::load_volume(const Volume& volume) {
  const int py = padded_dims_.y();
  const std::size_t row_floats = plans_->row_floats;
  const std::size_t nx = static_cast<std::size_t>(volume.nx());
  float* buf = plans_->buffer.get();
  tbb::parallel_for(0, padded_dims_.z(), [&](int z) {
    for (int y = 0; y < py; ++y) {
      float* row = buf + (static_cast<std::size_t>(z) * py + y) * row_floats;
      if (z < volume.nz() && y < volume.ny()) {
        std::memcpy(row, volume.row(y, z), nx * sizeof(float));
        std::fill(row + nx, row + row_floats, 0.0f);
      } else {
        std::fill(row, row + row_floats, 0.0f);
      }
    }
  });
}

void FftConvolver::store_volume(Volume& volume) const {
  const std::size_t row_floats = plans_->row_floats;
  const std::size_t nx = static_cast<std::size_t>(volume.nx());
  const float* buf = plans_->buffer.get();
  tbb::parallel_for(0, volume.nz(), [&](int z) {
    for (int y = 0; y < volume.ny(); ++y) {
      const float* row = buf + (static_cast<std::size_t>(z) * padded_dims_.y() + y) * row_floats;
      std::memcpy(volume.row(y, z), row, nx * sizeof(float));
    }
  });
}

void FftConvolver::convolve(Volume& volume) { convolve(volume, volume); }

void FftConvolver::convolve(const Volume& in, Volume& out) {
  if (in.dims() != volume_dims_) {
    throw std::invalid_argument("FftConvolver::convolve: volume dims differ from the planned ones");
  }
  load_volume(in);
  if (&out != &in) {
    if (out.dims() != in.dims()) out = Volume(in.dims());
    out.set_voxel_size_um(in.voxel_size_um());
    out.set_origin_um(in.origin_um());
  }
  fftwf_execute(plans_->forward);
  // Written out: std::complex's operator* goes through __mulsc3 (C99 Annex G inf/NaN rules),
  // several times slower, and a spectrum of finite values needs none of that.
  float* s = plans_->buffer.get();
  const float* k = reinterpret_cast<const float*>(plans_->kernel_spectrum.get());
  parallel_chunks(plans_->complex_count, [&](std::size_t first, std::size_t last) {
    for (std::size_t n = first; n != last; ++n) {
      const float a = s[2 * n], b = s[2 * n + 1];
      const float c = k[2 * n], d = k[2 * n + 1];
      s[2 * n] = a * c - b * d;
      s[2 * n + 1] = a * d + b * c;
    }
  });
  fftwf_execute(plans_->backward);
  store_volume(out);
}

}  // namespace filosim
