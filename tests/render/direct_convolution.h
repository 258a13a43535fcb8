#pragma once
// The linear convolution by its definition, term by term in double, for checking the fast
// paths (FFT, separable passes) on small volumes.
#include "render/volume.h"

namespace filosim::test {

/// out(x) = Σ_m in(x − (m − c)) kernel(m), zero outside the volume, c = kernel.dims() / 2.
inline Volume direct_convolution(const Volume& in, const Volume& kernel) {
  const Vec3i c = kernel.dims() / 2;
  Volume out(in.dims(), in.voxel_size_um(), in.origin_um());
  for (int k = 0; k < in.nz(); ++k) {
    for (int j = 0; j < in.ny(); ++j) {
      for (int i = 0; i < in.nx(); ++i) {
        double sum = 0.0;
        for (int mk = 0; mk < kernel.nz(); ++mk) {
          const int z = k - (mk - c.z());
          if (z < 0 || z >= in.nz()) continue;
          for (int mj = 0; mj < kernel.ny(); ++mj) {
            const int y = j - (mj - c.y());
            if (y < 0 || y >= in.ny()) continue;
            for (int mi = 0; mi < kernel.nx(); ++mi) {
              const int x = i - (mi - c.x());
              if (x < 0 || x >= in.nx()) continue;
              sum += static_cast<double>(in(x, y, z)) * kernel(mi, mj, mk);
            }
          }
        }
        out(i, j, k) = static_cast<float>(sum);
      }
    }
  }
  return out;
}

}  // namespace filosim::test
