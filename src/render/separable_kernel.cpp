#include "render/separable_kernel.h"

#include <algorithm>
#include <cmath>

namespace filosim {

std::optional<SeparableKernel> separate_kernel(const Volume& kernel, double tolerance) {
  if (kernel.empty()) return std::nullopt;
  // For K = a ⊗ b ⊗ c the marginals are a · Σb Σc, b · Σa Σc and c · Σa Σb, so with
  // S = ΣK = Σa Σb Σc the factors (marginal_x / S, marginal_y / S, marginal_z) reproduce K.
  // Whether K is that product is then checked voxel by voxel.
  SeparableKernel f;
  f.x.assign(static_cast<std::size_t>(kernel.nx()), 0.0);
  f.y.assign(static_cast<std::size_t>(kernel.ny()), 0.0);
  f.z.assign(static_cast<std::size_t>(kernel.nz()), 0.0);
  double sum = 0.0, peak = 0.0;
  for (int k = 0; k < kernel.nz(); ++k) {
    for (int j = 0; j < kernel.ny(); ++j) {
      const float* row = kernel.row(j, k);
      for (int i = 0; i < kernel.nx(); ++i) {
        const double v = row[i];
        if (!(v >= 0.0) || !std::isfinite(v)) return std::nullopt;
        f.x[static_cast<std::size_t>(i)] += v;
        f.y[static_cast<std::size_t>(j)] += v;
        f.z[static_cast<std::size_t>(k)] += v;
        sum += v;
        peak = std::max(peak, v);
      }
    }
  }
  if (!(sum > 0.0)) return std::nullopt;
  for (double& v : f.x) v /= sum;
  for (double& v : f.y) v /= sum;
  const double limit = tolerance * peak;
  for (int k = 0; k < kernel.nz(); ++k) {
    for (int j = 0; j < kernel.ny(); ++j) {
      const float* row = kernel.row(j, k);
      const double yz = f.y[static_cast<std::size_t>(j)] * f.z[static_cast<std::size_t>(k)];
      for (int i = 0; i < kernel.nx(); ++i) {
        if (!(std::abs(row[i] - f.x[static_cast<std::size_t>(i)] * yz) <= limit)) {
          return std::nullopt;
        }
      }
    }
  }
  return f;
}

}  // namespace filosim
