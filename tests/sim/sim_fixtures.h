#pragma once
// Whole scenes for the stepper tests: a scene of scenes/validation/ (or one built in code), its
// rest geometry and a Simulation on them, kept together because the Simulation refers to both.
#include <memory>
#include <string>

#include "geometry/cell_geometry.h"
#include "scene/scene.h"
#include "sim/simulation.h"
#include "surface_audit.h"

namespace filosim::test {

/// scenes/validation/<file> loaded.
Scene validation_scene(const std::string& file);

class SceneRun {
 public:
  /// Builds the geometry (build_geometry) and the simulation of `scene`.
  explicit SceneRun(Scene scene);
  /// The same on a geometry made elsewhere (e.g. a remeshed body).
  SceneRun(Scene scene, Geometry geometry);
  SceneRun(const SceneRun&) = delete;
  SceneRun& operator=(const SceneRun&) = delete;

  const Scene& scene() const { return scene_; }
  const Geometry& geometry() const { return geometry_; }
  Simulation& sim() { return *sim_; }
  const Simulation& sim() const { return *sim_; }

  /// Body `cell` (0-based) at the current state, for the audit.
  PlacedSurface body_surface(const Frame& f, int cell) const {
    return {f.body_positions[static_cast<std::size_t>(cell)],
            geometry_.cells[static_cast<std::size_t>(cell)].surface};
  }
  /// The current frame (its index is the step count; tests only read positions).
  Frame now() const { return sim_->frame(0); }

 private:
  Scene scene_;
  Geometry geometry_;
  std::unique_ptr<Simulation> sim_;
};

/// Node positions x (3×n) in the frame of the first node (position x.col(0), rotation q0).
Mat3X in_root_frame(const Mat3X& x, const Quat& q0);

/// Mean position of the driven core nodes of `cell` in frame `f` minus their rest mean: the
/// core's translation [µm].
Vec3 core_translation(const SceneRun& run, const Frame& f, int cell);

}  // namespace filosim::test
