#include "collision/start_clearance.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "collision/scene_proximity.h"
#include "common/error.h"
#include "geometry/cell_body.h"

namespace filosim {
namespace {

const char* shape_name(ObstacleShape s) {
  switch (s) {
    case ObstacleShape::plane: return "plane";
    case ObstacleShape::box: return "box";
    case ObstacleShape::sphere: return "sphere";
    case ObstacleShape::mesh: return "mesh";
    case ObstacleShape::bullet: return "bullet";
  }
  return "obstacle";
}

const CellSpec& spec_of(const Scene& scene, int cell_label) {
  return scene.cells[static_cast<std::size_t>(cell_label - 1)];
}

// Who starts too close, in the user's words, and where the scene defines it.
struct Party {
  std::string title;
  SourceLocation where;
  bool generated_filopodium = false;
};

Party body_or_chain(const Scene& scene, const Geometry& g, int component) {
  const int cells = static_cast<int>(g.cells.size());
  if (component < cells) {
    const CellSpec& cell = spec_of(scene, g.cells[static_cast<std::size_t>(component)].label);
    return {"the body of " + cell_title(cell), cell_location(cell), false};
  }
  const FilopodiumGeometry& f = g.filopodia[static_cast<std::size_t>(component - cells)];
  const CellSpec& cell = spec_of(scene, f.cell);
  const int generated = cell.filopodia.count;
  const std::string title = "filopodium " + std::to_string(f.label) + " of " + cell_title(cell);
  if (f.index_in_cell < generated) return {title, cell_location(cell), true};
  const auto& spec = cell.explicit_filopodia[static_cast<std::size_t>(f.index_in_cell - generated)];
  return {title, spec.where.file.empty() ? cell_location(cell) : spec.where, false};
}

Party obstacle(const Scene& scene, int index) {
  if (index < static_cast<int>(scene.obstacles.size())) {
    const ObstacleSpec& o = scene.obstacles[static_cast<std::size_t>(index)];
    return {"obstacle " + std::to_string(index + 1) + " (" + shape_name(o.shape) + ")", o.where,
            false};
  }
  SourceLocation where;
  where.file = scene.source_file;
  where.key_path = "scene.walls";
  return {"the walls (the domain's faces)", where, false};
}

std::string gap_words(double gap_um) {
  std::ostringstream s;
  s.precision(3);
  if (gap_um < 0) {
    s << "they interpenetrate by " << -gap_um << " µm";
  } else {
    s << "their gap is " << gap_um << " µm";
  }
  return s.str();
}

}  // namespace

void check_obstacle_clearance(const Scene& scene, const Geometry& geometry) {
  const bool any = !scene.obstacles.empty() || scene.info.walls;
  if (!any || !scene.effects.mechanics || !scene.effects.collisions.obstacle) return;
  CollisionClasses only_obstacles;
  only_obstacles.obstacle = true;
  const double kept = scene.solver.contact_distance_um;
  const auto layer = make_scene_proximity(
      scene, geometry, {std::max(scene.solver.alarm_distance_um, kept), only_obstacles});
  const int first_obstacle = static_cast<int>(geometry.cells.size() + geometry.filopodia.size());
  // The deepest contact per (body or filopodium, obstacle): one message per pair, not per
  // triangle.
  std::map<std::pair<int, int>, double> worst;
  for (const Contact& c : layer->detect()) {
    if (!(c.gap_um < kept)) continue;
    const std::pair<int, int> key{c.a.component, c.b.component - first_obstacle};
    const auto [it, added] = worst.emplace(key, c.gap_um);
    if (!added) it->second = std::min(it->second, c.gap_um);
  }
  if (worst.empty()) return;
  std::vector<Diagnostic> d;
  std::ostringstream rule;
  rule.precision(3);
  rule << "bodies and filopodia must keep solver.contact_distance (" << kept
       << " µm) from obstacles and walls at the start";
  for (const auto& [pair, gap] : worst) {
    const Party a = body_or_chain(scene, geometry, pair.first);
    const Party b = obstacle(scene, pair.second);
    std::string message =
        a.title + " starts too close to " + b.title + ": " + gap_words(gap) + "; " + rule.str();
    message += a.generated_filopodium
                   ? " (generated filopodia avoid plane, box and sphere obstacles and the walls "
                     "when they are placed; against mesh and .bullet obstacles lower "
                     "filopodia.length or move the cell)"
                   : ": move one of them";
    d.push_back({a.where, message});
    d.push_back({b.where, b.title + " is the other party"});
  }
  throw InputError(std::move(d));
}

}  // namespace filosim
