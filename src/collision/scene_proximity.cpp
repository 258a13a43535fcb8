#include "collision/scene_proximity.h"

#include <stdexcept>

#include "geometry/component_index.h"

namespace filosim {

std::unique_ptr<ProximityLayer> make_scene_proximity(const Scene& scene, const Geometry& geometry) {
  if (!scene.effects.collisions.any()) return nullptr;
  return make_scene_proximity(
      scene, geometry, ProximitySettings{scene.solver.alarm_distance_um, scene.effects.collisions});
}

std::unique_ptr<ProximityLayer> make_scene_proximity(const Scene& scene, const Geometry& geometry,
                                                     const ProximitySettings& settings) {
  const CollisionClasses& classes = settings.classes;
  auto layer = std::make_unique<ProximityLayer>(settings);
  const ComponentIndex index(scene, geometry);
  for (const CellGeometry& cell : geometry.cells) {
    layer->add_body(cell.label, cell.surface, cell.mesh.rest_positions);
  }
  for (int j = 0; j < index.filopodia(); ++j) {
    const FilopodiumGeometry& f = geometry.filopodia[static_cast<std::size_t>(j)];
    const int cell = index.cell_of(index.filopodium(j));
    if (cell < 0 || cell >= index.cells()) {
      throw std::invalid_argument("a filopodium's cell has no body");
    }
    layer->add_chain(f.cell, f.radius_um, f.rest_positions,
                     {index.body(cell), f.root_embedding.tet});
  }
  if (classes.obstacle) {
    for (const ObstacleSpec& o : scene.obstacles) layer->add_obstacle(o);
    if (scene.info.walls) layer->add_walls(scene.info.domain_min_um, scene.info.domain_max_um);
  }
  return layer;
}

void set_frame_positions(ProximityLayer& layer, const ComponentIndex& index, const Frame& frame) {
  for (int c = 0; c < index.cells(); ++c) {
    layer.set_positions(index.body(c), frame.body_positions[static_cast<std::size_t>(c)]);
  }
  for (int k = 0; k < index.filopodia(); ++k) {
    layer.set_positions(index.filopodium(k),
                        frame.filopodium_positions[static_cast<std::size_t>(k)]);
  }
}

}  // namespace filosim
