#pragma once
// One contact record = one constraint row (docs/architecture.md, "Contacts" and "Collision").
//
// Conventions, for every pair kind:
// - Side a and side b: a has the smaller component id, except that an obstacle is always b. For
//   two segments of one chain, a has the smaller segment index.
// - point: a point on the primitive's core, i.e. on the triangle, on the capsule's axis, or on
//   the obstacle's surface: the closest one, or the one the rules below name; for triangles and
//   segments it is exactly Σ weights[i] · x(nodes[i]) at the positions it was measured at.
// - normal n: unit, from a to b: moving b along n (or a against it) opens the gap.
// - gap_um = n · (b.point − a.point) − (a.radius_um + b.radius_um): the signed
//   surface-to-surface distance along n, positive when apart. The constraint layer subtracts
//   contact_distance from it.
// When the surfaces already interpenetrate the gap is negative and n still pushes the pair
// apart:
// - Two body surfaces (triangle against triangle, different cells or within one): the row
//   pushes along the bisector of the two outward normals, n = normalize(n_a − n_b), along which
//   every pair of a contact patch pushes the same way, and the gap is measured along n between
//   the points of the two triangles that face each other along it: gap = −(how far b must move
//   along n until the triangles only touch), negative when they cross. The closest-point
//   direction is no row direction here: when a vertex slides past an edge of the other surface
//   the triangles cross without either closest point lying behind the other face, and that
//   direction flips while the distance stays positive. Triangles within the alarm distance that
//   do not face each other along n (no line along n meets both) are no contact: they cannot meet
//   by moving along it, and the neighbouring pairs that face carry the patch there. Where the
//   outward normals are alike (parallel, same way), there is no bisector: the pair is then
//   measured as disjoint primitives are (below), touching ones along n_a.
// - Disjoint primitives other than two triangles (positive core distance d along the unit
//   direction u from a's point to b's): n = u and gap = d − radii, unless one point lies
//   directly behind the other side's triangle (its orthogonal projection onto the triangle's
//   plane falls inside the triangle, on the side opposite the outward normal): then that point
//   is inside the body (or mesh obstacle) there, n = −u and gap = −d − radii. Only "directly
//   behind a face" counts as inside: behind a triangle's edge or vertex a point may well be
//   outside the body, so those pairs keep the unsigned distance.
// - A capsule axis crossing a triangle, or a capsule axis or triangle intersecting a convex
//   obstacle: EPA's minimal separation (used_epa = true). For a capsule through a triangle it
//   is kept where it leaves through the triangle's face; where it would leave sideways through
//   an edge or inwards, which for a body's surface leads into the neighbouring triangle or
//   deeper into the body, n moves the capsule out along the triangle's outward normal and the
//   gap is −(the axis's depth along that normal) − r.
// - Crossing capsule axes: n is the common perpendicular of the axes (either side separates;
//   the one whose largest component is positive); gap = −(r_a + r_b), exactly the separation
//   along n.
// - Plane obstacles: the solid is behind the plane; the gap is the signed height of the
//   primitive's lowest point above the plane, minus its radius.
// - Mesh obstacles (a triangle surface, closed and wound outwards, whatever it came from): the
//   rules above are for two bodies, where either side may be the one a point is inside. Against
//   a mesh face the closest points mislead: a point just under a face, beside the edge it shares
//   with its neighbour (the diagonal of a box's side, say), has its closest point of the face on
//   that edge, not directly behind, so its unsigned direction would pull it further in while the
//   neighbour's row pushes it out. So a face is a piece of the obstacle's surface wherever the
//   primitive's core lies over or under it along its outward normal N: n = −N, gap = the core's
//   lowest height above the face's plane within that overlap, minus the radius; not where that
//   lowest point is less deep behind (or in front of) the plane of a face folding convexly away
//   around it, since that side is then nearer and holds it with its own row. Beside the face the
//   closest-point distance along its direction is the row instead, if smaller, only where the
//   face's closest point is on a convex fold or a border of the surface and the core's closest
//   point is outside the mesh there (in front of the face and beyond the neighbour across that
//   rim): where a capsule's round meets a box's edge while its axis is over neither face. On a flat
//   or concave rim the neighbour's plane covers the point, and such a row would push it sideways.
//   Pairs with neither give no contact. Of a primitive's rows against one obstacle, those on one
//   plane (coplanar faces) are one constraint: only the smallest gap is kept. A point behind a face
//   is taken as inside, so parts of a mesh obstacle thinner than the alarm distance are not
//   supported.
// Which pairs are reported: every pair of an enabled class whose unsigned surface distance is
// below the alarm distance (of two body triangles: those that face each other along n) (planes:
// whose signed height is; a point further inside a body than the alarm distance is not seen from
// the faces above it, and proactive detection keeps it from getting there). One contact per pair of
// primitives; an obstacle's primitives are its convex pieces, triangles and planes.
#include <array>
#include <cstdint>
#include <tuple>

#include "common/types.h"

namespace filosim {

/// The pair classes of effects.collisions (docs/scene-format.md, [effects]).
enum class PairClass : std::uint8_t {
  body_body,              ///< bodies of two different cells
  body_filopodium,        ///< a body and a filopodium of another cell
  filopodium_filopodium,  ///< filopodia of two different cells
  self,                   ///< within one cell (filopodium–own body beyond the root, ...)
  obstacle,               ///< an obstacle or wall against a body or a filopodium
};

const char* to_string(PairClass c);

enum class PrimitiveKind : std::uint8_t {
  triangle,  ///< a body's boundary triangle: 3 nodes with barycentric weights
  segment,   ///< a chain segment (a capsule): 2 nodes with weights (1 − t, t)
  obstacle,  ///< a piece of a static obstacle: no nodes
};

/// One side of a contact.
struct ContactSide {
  int component = -1;  ///< the ProximityLayer's component id
  /// Triangle: column of the body's Surface::triangles; segment: i for nodes (i, i + 1);
  /// obstacle: the piece of the obstacle (its triangle for meshes). For warm-start matching.
  int primitive = -1;
  PrimitiveKind kind = PrimitiveKind::obstacle;
  int node_count = 0;                    ///< 3 (triangle), 2 (segment), 0 (obstacle)
  std::array<int, 3> nodes{-1, -1, -1};  ///< body: mesh node indices; chain: node indices
  Vec3 weights = Vec3::Zero();           ///< interpolation weights of nodes, summing to 1
  Vec3 point_um = Vec3::Zero();          ///< closest point on the core [µm]
  double radius_um = 0.0;                ///< capsule radius; 0 for triangles and obstacles

  /// Σ weights[i] · x(nodes[i]): the side's point at node positions x (its component's);
  /// zero for an obstacle.
  Vec3 point_at(const Mat3X& x) const {
    Vec3 p = Vec3::Zero();
    for (int i = 0; i < node_count; ++i)
      p += weights[i] * x.col(nodes[static_cast<std::size_t>(i)]);
    return p;
  }
};

/// The two primitives of a pair, in contact.h's side order: what identifies a contact from step
/// to step (held pairs, warm starts).
struct PrimitivePair {
  int component_a = -1;
  int primitive_a = -1;
  int component_b = -1;
  int primitive_b = -1;
  PairClass pair_class = PairClass::body_body;

  auto key() const { return std::tie(component_a, primitive_a, component_b, primitive_b); }
  bool operator==(const PrimitivePair& o) const { return key() == o.key(); }
  bool operator<(const PrimitivePair& o) const { return key() < o.key(); }
};

struct Contact {
  ContactSide a;
  ContactSide b;
  Vec3 normal = Vec3::UnitZ();  ///< unit, from a to b
  double gap_um = 0.0;          ///< n · (b.point − a.point) − (a.radius + b.radius) [µm]
  PairClass pair_class = PairClass::body_body;
  bool used_epa = false;  ///< the penetration depth came from Bullet's EPA

  PrimitivePair primitives() const {
    return {a.component, a.primitive, b.component, b.primitive, pair_class};
  }
  /// Between two body surfaces (triangle against triangle).
  bool between_surfaces() const {
    return a.kind == PrimitiveKind::triangle && b.kind == PrimitiveKind::triangle;
  }
  /// With a filopodium segment on either side.
  bool with_filopodium() const {
    return a.kind == PrimitiveKind::segment || b.kind == PrimitiveKind::segment;
  }
};

}  // namespace filosim
