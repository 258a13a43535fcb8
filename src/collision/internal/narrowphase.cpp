#include "collision/internal/narrowphase.h"

#include "collision/internal/exact_pairs.h"
#include "collision/internal/gjk_pairs.h"

namespace filosim {
namespace {

// a's primitive against an obstacle piece or plane (b).
std::optional<PairGeometry> against_obstacle(const ProximityComponent& a, int pa,
                                             const ObstacleSet& obstacle, int pb, GjkQuery& gjk,
                                             double alarm_um) {
  const int pieces = static_cast<int>(obstacle.pieces().size());
  const bool body = a.kind == ComponentKind::body;
  if (pb >= pieces) {
    const Plane& plane = obstacle.planes()[static_cast<std::size_t>(pb - pieces)];
    return body ? triangle_plane(a.body->triangle(pa), plane)
                : capsule_plane(a.chain->capsule(pa), plane);
  }
  const ObstacleSet::Piece& piece = obstacle.pieces()[static_cast<std::size_t>(pb)];
  if (!piece.convex) {
    // A mesh's face, not a body's: its plane is the surface wherever the primitive is over it
    // (contact.h, "Mesh obstacles"); closest points alone flip beside its rim.
    if (body) return core_mesh_face(a.body->triangle(pa), 0.0, piece.face, alarm_um);
    const Capsule c = a.chain->capsule(pa);
    return core_mesh_face(c.axis, c.radius_um, piece.face, alarm_um);
  }
  const btTransform pose = obstacle.pose(piece);
  if (body) return triangle_convex(gjk, a.body->triangle(pa), *piece.convex, pose, alarm_um);
  return capsule_convex(gjk, a.chain->capsule(pa), *piece.convex, pose, alarm_um);
}

std::optional<PairGeometry> pair_geometry(const ProximityComponent& a, int pa,
                                          const ProximityComponent& b, int pb, GjkQuery& gjk,
                                          double alarm_um) {
  using K = ComponentKind;
  if (b.kind == K::obstacle) return against_obstacle(a, pa, *b.obstacle, pb, gjk, alarm_um);
  if (a.kind == K::body && b.kind == K::body) {
    return triangle_pair(a.body->triangle(pa), b.body->triangle(pb), alarm_um);
  }
  if (a.kind == K::chain && b.kind == K::chain) {
    return capsule_pair(a.chain->capsule(pa), b.chain->capsule(pb));
  }
  if (a.kind == K::chain) {
    return capsule_triangle(gjk, a.chain->capsule(pa), b.body->triangle(pb), alarm_um);
  }
  const auto g = capsule_triangle(gjk, b.chain->capsule(pb), a.body->triangle(pa), alarm_um);
  if (!g) return std::nullopt;
  return swapped(*g);
}

ContactSide side(const ProximityComponent& c, int component, int primitive, const Vec3& weights,
                 const Vec3& point) {
  ContactSide s;
  s.component = component;
  s.primitive = primitive;
  s.point_um = point;
  switch (c.kind) {
    case ComponentKind::body:
      s.kind = PrimitiveKind::triangle;
      s.node_count = 3;
      for (int i = 0; i < 3; ++i) s.nodes[i] = c.body->triangles(i, primitive);
      s.weights = weights;
      break;
    case ComponentKind::chain:
      s.kind = PrimitiveKind::segment;
      s.node_count = 2;
      s.nodes = {primitive, primitive + 1, -1};
      s.weights = Vec3(weights[0], weights[1], 0.0);
      s.radius_um = c.chain->radius_um();
      break;
    case ComponentKind::obstacle: s.kind = PrimitiveKind::obstacle; break;
  }
  return s;
}

}  // namespace

std::optional<Contact> narrowphase(const ComponentList& components, const PrimitivePair& k,
                                   GjkQuery& gjk, double alarm_um) {
  const ProximityComponent& a = components[static_cast<std::size_t>(k.component_a)];
  const ProximityComponent& b = components[static_cast<std::size_t>(k.component_b)];
  const auto g = pair_geometry(a, k.primitive_a, b, k.primitive_b, gjk, alarm_um);
  if (!g) return std::nullopt;
  Contact c;
  c.a = side(a, k.component_a, k.primitive_a, g->weights_a, g->point_a);
  c.b = side(b, k.component_b, k.primitive_b, g->weights_b, g->point_b);
  c.normal = g->normal;
  c.gap_um = c.normal.dot(c.b.point_um - c.a.point_um) - (c.a.radius_um + c.b.radius_um);
  c.pair_class = k.pair_class;
  c.used_epa = g->used_epa;
  // Two surfaces were judged by their distance already; their gap is along the bisector, which
  // may be longer.
  if (!c.between_surfaces() && !(c.gap_um < alarm_um)) return std::nullopt;
  return c;
}

}  // namespace filosim
