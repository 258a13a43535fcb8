#pragma once
// The proximity layer of a scene: what the stepper builds when effects.collisions is not empty.
#include <memory>

#include "collision/proximity_layer.h"
#include "geometry/cell_geometry.h"
#include "geometry/component_index.h"
#include "geometry/frame.h"
#include "scene/scene.h"

namespace filosim {

/// None when effects.collisions is empty: then nothing of Bullet is created at all. Otherwise
/// the component ids are those of geometry/component_index.h, each filopodium rooted in its
/// cell's body; the obstacles and walls (walls = true) are added only when the obstacle class
/// is on. Positions are the rest positions. Throws InputError for unreadable obstacle files.
std::unique_ptr<ProximityLayer> make_scene_proximity(const Scene& scene, const Geometry& geometry);
/// The same with other settings than the scene's (the start check queries only the obstacle
/// class): obstacles and walls are added when settings.classes.obstacle is on.
std::unique_ptr<ProximityLayer> make_scene_proximity(const Scene& scene, const Geometry& geometry,
                                                     const ProximitySettings& settings);

/// Hands a frame's body and filopodium positions to a layer of make_scene_proximity.
void set_frame_positions(ProximityLayer& layer, const ComponentIndex& index, const Frame& frame);

}  // namespace filosim
