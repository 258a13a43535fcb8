#include "collision/scene_proximity.h"

#include <stdexcept>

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
  for (const CellGeometry& cell : geometry.cells) {
    layer->add_body(cell.label, cell.surface, cell.mesh.rest_positions);
  }
  for (const FilopodiumGeometry& f : geometry.filopodia) {
    int body = -1;
    for (std::size_t i = 0; i < geometry.cells.size(); ++i) {
      if (geometry.cells[i].label == f.cell) body = body_component(static_cast<int>(i));
    }
    if (body < 0) throw std::invalid_argument("a filopodium's cell has no body");
    layer->add_chain(f.cell, f.radius_um, f.rest_positions, {body, f.root_embedding.tet});
  }
  if (classes.obstacle) {
    for (const ObstacleSpec& o : scene.obstacles) layer->add_obstacle(o);
    if (scene.info.walls) layer->add_walls(scene.info.domain_min_um, scene.info.domain_max_um);
  }
  return layer;
}

}  // namespace filosim
