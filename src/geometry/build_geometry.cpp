#include "geometry/build_geometry.h"

#include <sstream>

#include "common/error.h"
#include "common/interrupt.h"
#include "geometry/cell_body.h"
#include "geometry/clearance_world.h"
#include "geometry/filopodia_placement.h"

namespace filosim {
namespace {

std::string gap_text(double gap_um) {
  if (gap_um == -kNoGap) return "one lies inside the other";
  std::ostringstream s;
  s.precision(3);
  if (gap_um <= 0) {
    s << "they interpenetrate";
  } else {
    s << "their gap is " << gap_um << " µm";
  }
  return s.str();
}

[[noreturn]] void body_conflict_error(const Scene& scene, std::size_t k, const Conflict& c) {
  const CellSpec& cell = scene.cells[k];
  const CellSpec& other = scene.cells[static_cast<std::size_t>(c.cell)];
  std::ostringstream msg;
  msg.precision(3);
  msg << cell_title(cell) << " overlaps " << cell_title(other) << ": ";
  if (c.with == Conflict::With::body) {
    msg << "the bodies of " << cell_title(cell) << " and " << cell_title(other)
        << " come too close (" << gap_text(c.gap_um) << ")";
  } else {
    msg << "the body of " << cell_title(cell) << " comes too close to filopodium " << c.filopodium
        << " of " << cell_title(other) << " (" << gap_text(c.gap_um)
        << "); a later cell cannot move an earlier cell's filopodia";
  }
  msg << "; bodies and filopodia of different cells must keep solver.contact_distance ("
      << scene.solver.contact_distance_um << " µm) at the start: move the cells apart";
  throw InputError(
      std::vector<Diagnostic>{{cell_location(cell), msg.str()},
                              {cell_location(other), cell_title(other) + " is the other cell"}});
}

}  // namespace

Geometry build_geometry(const Scene& scene) {
  if (!(scene.solver.contact_distance_um > 0)) {
    SourceLocation where;
    where.file = scene.source_file;
    where.key_path = "solver.contact_distance";
    throw InputError(where, "solver.contact_distance must be positive");
  }
  Geometry g;
  ClearanceWorld world(scene.solver.contact_distance_um, scene.effects.collisions.self);
  // Only obstacles that the run simulates hold filopodia off, so only those constrain the start.
  if (scene.effects.mechanics && scene.effects.collisions.obstacle) {
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
      if (const auto o = analytic_obstacle(scene.obstacles[i])) {
        world.add_obstacle(static_cast<int>(i), *o);
      }
    }
    if (scene.info.walls) {
      for (const auto& wall : domain_walls(scene.info.domain_min_um, scene.info.domain_max_um)) {
        world.add_obstacle(static_cast<int>(scene.obstacles.size()), wall);
      }
    }
  }
  int next_label = 1;
  for (std::size_t k = 0; k < scene.cells.size(); ++k) {
    CellGeometry body = build_cell_body(scene, scene.cells[k]);
    check_interrupt();  // a Ctrl-C during meshing stops before the next cell's
    if (const auto c = world.body_conflict(body.mesh, body.surface)) {
      body_conflict_error(scene, k, *c);
    }
    world.add_body(static_cast<int>(k), body.mesh, body.surface);
    std::vector<FilopodiumGeometry> filopodia = place_filopodia(scene, k, body, world, next_label);
    next_label += static_cast<int>(filopodia.size());
    for (auto& f : filopodia) g.filopodia.push_back(std::move(f));
    g.cells.push_back(std::move(body));
  }
  return g;
}

}  // namespace filosim
