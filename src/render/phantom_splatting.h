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
  explicit PhantomSplatter(const VoxelGridGeometry& grid) : phantom_(grid) {}

  /// Makes the phantom the count of `positions` per voxel and returns how many particles fall
  /// outside the grid (cells may leave the imaged volume). Parallel; counts are added as
  /// integer-valued floats (exact below 2²⁴ per voxel), so the result does not depend on the
  /// order of the additions or on the thread count.
  std::int64_t splat(const ParticlePositions& positions);

  const PhantomGrid& phantom() const { return phantom_; }

 private:
  PhantomGrid phantom_;
  /// The voxel of each particle in the last splat (−1 outside). The paper-sized phantom has
  /// ~5·10⁷ voxels for ~2·10⁵ particles: resetting the voxels the last frame filled costs a
  /// particle count, clearing the whole grid ~200 MB of memory traffic per frame.
  std::vector<std::int64_t> voxel_;
};

}  // namespace filosim
