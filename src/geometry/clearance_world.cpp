#include "geometry/clearance_world.h"

#include <numbers>

namespace filosim {
namespace {

// One node of `mesh` (its first) is inside the body that `locator` indexes: with no surface
// crossing between them, then all of it is.
bool first_node_inside(const TetMesh& mesh, const TetLocator& locator) {
  return mesh.node_count() > 0 && locator.locate(mesh.rest_positions.col(0)).has_value();
}

}  // namespace

std::optional<Conflict> ClearanceWorld::body_conflict(const TetMesh& mesh,
                                                      const Surface& surface) const {
  const SurfaceIndex index(mesh.rest_positions, surface);
  const TetLocator locator(mesh);
  for (const auto& b : bodies_) {
    const double gap = surface_gap(index, b->surface, contact_);
    if (gap < contact_) return Conflict{Conflict::With::body, b->cell, 0, gap};
    if (first_node_inside(mesh, *b->locator) || first_node_inside(b->mesh, locator)) {
      return Conflict{Conflict::With::body, b->cell, 0, -kNoGap};
    }
  }
  for (const Chain& c : chains_) {
    const double gap = chain_surface_gap(c.nodes, c.radius, 0, index, contact_);
    if (gap < contact_) return Conflict{Conflict::With::filopodium, c.cell, c.label, gap};
  }
  return std::nullopt;
}

void ClearanceWorld::add_body(int cell, const TetMesh& mesh, const Surface& surface) {
  auto b =
      std::make_unique<Body>(Body{cell, mesh, SurfaceIndex(mesh.rest_positions, surface), nullptr});
  b->locator = std::make_unique<TetLocator>(b->mesh);
  bodies_.push_back(std::move(b));
}

std::optional<Conflict> ClearanceWorld::filopodium_conflict(int cell, const Mat3X& nodes,
                                                            double radius) const {
  // Capsules closer than this along the chain overlap wherever segments are shorter than the
  // diameter; pairs further apart must not touch (a chain curling onto itself).
  const double separation = std::numbers::pi * (radius + 0.5 * contact_);
  const double self = chain_self_gap(nodes, radius, separation, contact_);
  if (self < contact_) return Conflict{Conflict::With::itself, cell, 0, self};
  // The root starts on its own body's surface: the segments that start within radius +
  // contact_distance of it along the chain lie that close to the surface by construction
  // (a short segment or a thick filopodium), so its own body is checked from the first segment
  // beyond.
  Eigen::Index beyond_root = 1;
  for (double arc = 0.0; beyond_root < nodes.cols() - 1; ++beyond_root) {
    arc += (nodes.col(beyond_root) - nodes.col(beyond_root - 1)).norm();
    if (arc >= radius + contact_) break;
  }
  for (const auto& b : bodies_) {
    if (b->cell == cell && !own_body_) continue;
    const Eigen::Index first = b->cell == cell ? beyond_root : 0;
    const double gap = chain_surface_gap(nodes, radius, first, b->surface, contact_);
    if (gap < contact_) return Conflict{Conflict::With::body, b->cell, 0, gap};
  }
  for (const Chain& c : chains_) {
    const double gap = chain_chain_gap(nodes, radius, c.nodes, c.radius, contact_);
    if (gap < contact_) return Conflict{Conflict::With::filopodium, c.cell, c.label, gap};
  }
  for (const auto& [index, obstacle] : obstacles_) {
    const double gap = chain_obstacle_gap(nodes, radius, obstacle);
    if (gap < contact_) return Conflict{Conflict::With::obstacle, index, 0, gap};
  }
  return std::nullopt;
}

void ClearanceWorld::add_filopodium(int cell, int label, const Mat3X& nodes, double radius) {
  chains_.push_back(Chain{cell, label, nodes, radius});
}

void ClearanceWorld::add_obstacle(int index, const AnalyticObstacle& obstacle) {
  obstacles_.emplace_back(index, obstacle);
}

}  // namespace filosim
