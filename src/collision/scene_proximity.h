#pragma once
// The proximity layer of a scene: what the stepper builds when effects.collisions is not empty.
#include <memory>

#include "collision/proximity_layer.h"
#include "geometry/cell_geometry.h"
#include "scene/scene.h"

namespace filosim {

/// None when effects.collisions is empty: then nothing of Bullet is created at all. Otherwise
/// component ids are, in order: the body of geometry.cells[i] is i; filopodium j
/// (geometry.filopodia[j]) is cells.size() + j, rooted in its cell's body; then, only when the
/// obstacle class is on, the scene's obstacles in file order and the walls (walls = true).
/// Positions are the rest positions. Throws InputError for unreadable obstacle files.
std::unique_ptr<ProximityLayer> make_scene_proximity(const Scene& scene, const Geometry& geometry);
/// The same with other settings than the scene's (the start check queries only the obstacle
/// class): obstacles and walls are added when settings.classes.obstacle is on.
std::unique_ptr<ProximityLayer> make_scene_proximity(const Scene& scene, const Geometry& geometry,
                                                     const ProximitySettings& settings);

/// Component ids of make_scene_proximity's layer.
inline int body_component(int cell_index) { return cell_index; }
inline int chain_component(const Geometry& g, int filopodium_index) {
  return static_cast<int>(g.cells.size()) + filopodium_index;
}

}  // namespace filosim
