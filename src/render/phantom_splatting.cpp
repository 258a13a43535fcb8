#include "render/phantom_splatting.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_reduce.h>

#include <atomic>
#include <functional>

namespace filosim {
namespace {

constexpr std::size_t kGrain = 8192;

}  // namespace

std::int64_t PhantomSplatter::splat(const ParticlePositions& positions) {
  float* values = phantom_.values.data();
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, voxel_.size(), kGrain),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t p = r.begin(); p != r.end(); ++p) {
          if (voxel_[p] < 0) continue;
          std::atomic_ref<float>(values[voxel_[p]]).store(0.0f, std::memory_order_relaxed);
        }
      });
  voxel_.resize(positions.size());
  const VoxelGridGeometry& grid = phantom_.grid;
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, positions.size(), kGrain), std::int64_t{0},
      [&](const tbb::blocked_range<std::size_t>& r, std::int64_t outside) {
        for (std::size_t p = r.begin(); p != r.end(); ++p) {
          const std::int64_t v = grid.voxel_of(positions.x[p], positions.y[p], positions.z[p]);
          voxel_[p] = v;
          if (v < 0) {
            ++outside;
            continue;
          }
          std::atomic_ref<float>(values[v]).fetch_add(1.0f, std::memory_order_relaxed);
        }
        return outside;
      },
      std::plus<>());
}

}  // namespace filosim
