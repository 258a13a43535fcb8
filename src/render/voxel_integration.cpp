#include "render/voxel_integration.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <tbb/parallel_for.h>

namespace filosim {

void integrate_over_output_voxels(const Volume& fine, const Vec3i& oversampling, Volume& out) {
  const Vec3i& o = oversampling;
  const bool multiple = o.minCoeff() >= 1 && fine.dims().x() % o.x() == 0 &&
                        fine.dims().y() % o.y() == 0 && fine.dims().z() % o.z() == 0;
  if (!multiple) {
    throw std::invalid_argument(
        "integrate_over_output_voxels: phantom dims are not a multiple of the oversampling");
  }
  const Vec3i dims = fine.dims().cwiseQuotient(o);
  const Vec3 voxel = fine.voxel_size_um().cwiseProduct(o.cast<double>());
  if (out.dims() != dims) out = Volume(dims);
  out.set_voxel_size_um(voxel);
  out.set_origin_um(fine.origin_um());
  tbb::parallel_for(0, dims.z(), [&](int k) {
    std::vector<double> acc(static_cast<std::size_t>(dims.x()));
    for (int j = 0; j < dims.y(); ++j) {
      std::fill(acc.begin(), acc.end(), 0.0);
      for (int c = 0; c < o.z(); ++c) {
        for (int b = 0; b < o.y(); ++b) {
          const float* row = fine.row(j * o.y() + b, k * o.z() + c);
          for (int i = 0; i < dims.x(); ++i) {
            const float* block = row + static_cast<std::size_t>(i) * o.x();
            double s = 0.0;
            for (int a = 0; a < o.x(); ++a) s += block[a];
            acc[static_cast<std::size_t>(i)] += s;
          }
        }
      }
      float* dst = out.row(j, k);
      for (int i = 0; i < dims.x(); ++i)
        dst[i] = static_cast<float>(acc[static_cast<std::size_t>(i)]);
    }
  });
}

}  // namespace filosim
