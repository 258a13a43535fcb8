#include "render/phantom_splatting.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_reduce.h>

#include <functional>
#include <utility>

namespace filosim {
namespace {

constexpr std::size_t kGrain = 8192;

}  // namespace

PhantomSplatter::PhantomSplatter(const VoxelGridGeometry& grid)
    : phantom_(grid),
      filled_start_(static_cast<std::size_t>(grid.size.z()) + 1, 0),
      last_filled_start_(filled_start_) {}

std::int64_t PhantomSplatter::splat(const ParticlePositions& positions) {
  const VoxelGridGeometry& grid = phantom_.grid;
  voxel_.resize(positions.size());
  const std::int64_t outside = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, positions.size(), kGrain), std::int64_t{0},
      [&](const tbb::blocked_range<std::size_t>& r, std::int64_t out) {
        for (std::size_t p = r.begin(); p != r.end(); ++p) {
          voxel_[p] = grid.voxel_of(positions.x[p], positions.y[p], positions.z[p]);
          out += voxel_[p] < 0;
        }
        return out;
      },
      std::plus<>());

  // Bucket the voxels by slab (a counting sort: two passes over the particles).
  const std::int64_t slab = std::int64_t{grid.size.x()} * grid.size.y();
  std::fill(filled_start_.begin(), filled_start_.end(), 0);
  for (const std::int64_t v : voxel_) {
    if (v >= 0) ++filled_start_[v / slab + 1];
  }
  for (std::size_t k = 1; k < filled_start_.size(); ++k) filled_start_[k] += filled_start_[k - 1];
  filled_.resize(static_cast<std::size_t>(filled_start_.back()));
  std::vector<std::int64_t> cursor(filled_start_.begin(), filled_start_.end() - 1);
  for (const std::int64_t v : voxel_) {
    if (v >= 0) filled_[cursor[v / slab]++] = v;
  }

  float* values = phantom_.values.data();
  tbb::parallel_for(std::size_t{0}, filled_start_.size() - 1, [&](std::size_t k) {
    for (std::int64_t i = last_filled_start_[k]; i < last_filled_start_[k + 1]; ++i) {
      values[last_filled_[i]] = 0.0f;
    }
    for (std::int64_t i = filled_start_[k]; i < filled_start_[k + 1]; ++i) {
      values[filled_[i]] += 1.0f;
    }
  });
  std::swap(filled_, last_filled_);
  std::swap(filled_start_, last_filled_start_);
  return outside;
}

}  // namespace filosim
