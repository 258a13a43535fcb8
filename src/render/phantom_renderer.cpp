#include "render/phantom_renderer.h"

#include "common/stopwatch.h"

namespace filosim {

const PhantomGrid& PhantomRenderer::render(const Frame& frame) {
  Stopwatch clock;
  texture_->positions(frame, positions_);
  timing_.positions_s = clock.seconds();
  clock.restart();
  timing_.particles_outside = splatter_.splat(positions_);
  timing_.splatting_s = clock.seconds();
  return splatter_.phantom();
}

}  // namespace filosim
