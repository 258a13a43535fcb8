#pragma once
// The phantom of a frame: float32 particle counts per voxel of the phantom grid (paper
// Sect. 2.4: a voxel's intensity is proportional to the particles it holds).
#include <cstdint>
#include <vector>

#include "render/particle_cloud.h"
#include "render/phantom_grid.h"

namespace filosim {

class PhantomSplatter {
 public:
  explicit PhantomSplatter(const VoxelGridGeometry& grid);

  /// Makes the phantom the count of `positions` per voxel and returns how many particles fall
  /// outside the grid (cells may leave the imaged volume). Parallel over z slabs, each owned by
  /// one task, so no two tasks write one voxel; counts are sums of 1.0f, exact below 2²⁴, so
  /// the result does not depend on the thread count.
  std::int64_t splat(const ParticlePositions& positions);

  const PhantomGrid& phantom() const { return phantom_; }

 private:
  PhantomGrid phantom_;
  std::vector<std::int64_t> voxel_;  ///< per particle, its voxel this frame (−1 outside)
  /// The occupied voxels of a frame, bucketed by z slab: those of slab k are
  /// filled_[filled_start_[k] … filled_start_[k+1]). Kept for the last frame, because the
  /// paper-sized phantom has ~5·10⁷ voxels for ~2·10⁵ particles: resetting the voxels the last
  /// frame filled costs a particle count, clearing the whole grid ~200 MB of memory traffic.
  std::vector<std::int64_t> filled_, last_filled_;
  std::vector<std::int64_t> filled_start_, last_filled_start_;
};

}  // namespace filosim
