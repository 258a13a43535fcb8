#pragma once
// The phantom stage: per frame, the texture's particle positions and their counts per voxel
// of the phantom grid, with the time each took (run.json stages "texture" and "phantom").
#include <cstdint>

#include "geometry/frame.h"
#include "render/phantom_splatting.h"
#include "render/texture.h"

namespace filosim {

struct PhantomFrameTiming {
  double positions_s = 0.0;            ///< particle positions from the frame [s]
  double splatting_s = 0.0;            ///< counting them into the phantom [s]
  std::int64_t particles_outside = 0;  ///< particles outside the phantom grid this frame
};

class PhantomRenderer {
 public:
  /// `texture` must outlive the renderer. `grid` is the phantom grid (phantom_grid.h).
  PhantomRenderer(const Texture& texture, const VoxelGridGeometry& grid)
      : texture_(&texture), splatter_(grid) {}

  /// The phantom of `frame`: float32 particle counts per voxel. Valid until the next call.
  const PhantomGrid& render(const Frame& frame);

  const PhantomFrameTiming& last_timing() const { return timing_; }
  const ParticlePositions& positions() const { return positions_; }  ///< of the last frame
  const PhantomGrid& phantom() const { return splatter_.phantom(); }

 private:
  const Texture* texture_;
  PhantomSplatter splatter_;
  ParticlePositions positions_;
  PhantomFrameTiming timing_;
};

}  // namespace filosim
