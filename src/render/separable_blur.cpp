#include "render/separable_blur.h"

#include <algorithm>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace filosim {
namespace {

using Pass = SeparableBlur::Pass;

// The pass that convolves with g (centre at size / 2) and sums blocks of `block` outputs:
//   out[n] = Σ_{b < block} Σ_m in[n·block + b − (m − c)] g[m].
// With p = n·block + offset + q the input index, offset = c − (L − 1) and q = b − m + L − 1 in
// [0, L + block − 2], tap q collects every g[m] with m = b + L − 1 − q. For block = 1 this is g
// reversed: the convolution written as a correlation.
Pass block_sum_pass(const std::vector<double>& g, int block) {
  const int length = static_cast<int>(g.size());
  Pass pass;
  pass.stride = block;
  pass.offset = length / 2 - (length - 1);
  pass.taps.resize(static_cast<std::size_t>(length + block - 1));
  for (int q = 0; q < length + block - 1; ++q) {
    double w = 0.0;  // in double, then rounded once
    for (int b = 0; b < block; ++b) {
      const int m = b + length - 1 - q;
      if (m >= 0 && m < length) w += g[static_cast<std::size_t>(m)];
    }
    pass.taps[static_cast<std::size_t>(q)] = static_cast<float>(w);
  }
  return pass;
}

// The taps of `pass` that reach inside [0, length) for output n: q in [first, last).
struct TapRange {
  int first, last;
};
TapRange taps_inside(const Pass& pass, int n, int length) {
  const int p0 = n * pass.stride + pass.offset;
  const int count = static_cast<int>(pass.taps.size());
  return {std::clamp(-p0, 0, count), std::clamp(length - p0, 0, count)};
}

// dst[0, nx) = Σ_{q in range} taps[q] · row_of(p0 + q)[0, nx): whole rows at a time, so the
// inner loop runs over x and vectorises; each value sums its taps in increasing q.
template <class RowOf>
void accumulate_rows(float* __restrict dst, int nx, const Pass& pass, int p0, TapRange range,
                     RowOf&& row_of) {
  std::fill(dst, dst + nx, 0.0f);
  for (int q = range.first; q < range.last; ++q) {
    const float w = pass.taps[static_cast<std::size_t>(q)];
    const float* __restrict src = row_of(p0 + q);
    for (int i = 0; i < nx; ++i) dst[i] += w * src[i];
  }
}

template <class F>
void parallel_rows(int rows, F&& f) {
  tbb::parallel_for(tbb::blocked_range<int>(0, rows), [&](const tbb::blocked_range<int>& r) {
    for (int n = r.begin(); n != r.end(); ++n) f(n);
  });
}

// in (nx, ny, nz) → out (nx, ny, nz_out) along z.
void z_pass(const Pass& pass, const Volume& in, Volume& out) {
  const int ny = in.ny();
  // Row index y-major, so that the consecutive output planes of one y, which share most of
  // their input rows, run in one task while those rows are in cache.
  parallel_rows(ny * out.nz(), [&](int n) {
    const int j = n / out.nz(), k = n % out.nz();
    accumulate_rows(out.row(j, k), in.nx(), pass, k * pass.stride + pass.offset,
                    taps_inside(pass, k, in.nz()), [&](int z) { return in.row(j, z); });
  });
}

// in → out (same dims) along y.
void y_pass(const Pass& pass, const Volume& in, Volume& out) {
  parallel_rows(in.ny() * in.nz(), [&](int n) {
    const int k = n / in.ny(), j = n % in.ny();
    accumulate_rows(out.row(j, k), in.nx(), pass, j + pass.offset, taps_inside(pass, j, in.ny()),
                    [&](int y) { return in.row(y, k); });
  });
}

// volume ← the x pass of volume, row by row through a zero-padded copy of the row.
void x_pass(const Pass& pass, Volume& volume) {
  const int nx = volume.nx();
  const int count = static_cast<int>(pass.taps.size());
  const int rows = volume.ny() * volume.nz();
  tbb::parallel_for(tbb::blocked_range<int>(0, rows), [&](const tbb::blocked_range<int>& r) {
    // padded[s] = row[s + offset]: out[i] = Σ_q taps[q] · padded[i + q].
    std::vector<float> padded(static_cast<std::size_t>(nx + count - 1));
    const int lo = std::clamp(-pass.offset, 0, nx + count - 1);
    const int hi = std::clamp(nx - pass.offset, lo, nx + count - 1);
    for (int n = r.begin(); n != r.end(); ++n) {
      float* __restrict row = volume.data() + static_cast<std::size_t>(n) * nx;
      std::fill(padded.begin(), padded.end(), 0.0f);
      std::copy(row + (lo + pass.offset), row + (hi + pass.offset), padded.begin() + lo);
      std::fill(row, row + nx, 0.0f);
      for (int q = 0; q < count; ++q) {
        const float w = pass.taps[static_cast<std::size_t>(q)];
        const float* __restrict src = padded.data() + q;
        for (int i = 0; i < nx; ++i) row[i] += w * src[i];
      }
    }
  });
}

}  // namespace

SeparableBlur::SeparableBlur(const Vec3i& volume_dims, const SeparableKernel& kernel, int z_block)
    : volume_dims_(volume_dims),
      z_block_(z_block),
      x_(block_sum_pass(kernel.x, 1)),
      y_(block_sum_pass(kernel.y, 1)),
      z_(block_sum_pass(kernel.z, z_block)) {
  if (!(volume_dims.minCoeff() > 0) || !(z_block >= 1) || volume_dims.z() % z_block != 0) {
    throw std::invalid_argument("SeparableBlur: empty volume, or nz not a multiple of the z block");
  }
  if (kernel.x.empty() || kernel.y.empty() || kernel.z.empty()) {
    throw std::invalid_argument("SeparableBlur: empty kernel factor");
  }
}

double SeparableBlur::taps_per_voxel(const SeparableKernel& kernel, int z_block) {
  const double axial = static_cast<double>(kernel.z.size()) + z_block - 1;
  const double lateral = static_cast<double>(kernel.x.size() + kernel.y.size());
  return (axial + lateral) / z_block;
}

void SeparableBlur::blur_and_sum_z(const Volume& in, Volume& out) {
  if (in.dims() != volume_dims_) {
    throw std::invalid_argument("SeparableBlur: volume dims differ from the planned ones");
  }
  const Vec3i reduced(volume_dims_.x(), volume_dims_.y(), volume_dims_.z() / z_block_);
  if (z_reduced_.dims() != reduced) z_reduced_ = Volume(reduced);
  if (out.dims() != reduced) out = Volume(reduced);
  out.set_voxel_size_um(in.voxel_size_um().cwiseProduct(Vec3(1.0, 1.0, z_block_)));
  out.set_origin_um(in.origin_um());
  z_pass(z_, in, z_reduced_);
  y_pass(y_, z_reduced_, out);
  x_pass(x_, out);
}

}  // namespace filosim
