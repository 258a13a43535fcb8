#pragma once
// The primitives the narrowphase works on, and the geometry of one pair's contact before it is
// attached to components (contact.h states the conventions this produces).
#include <array>
#include <vector>

#include "common/types.h"

namespace filosim {

/// A triangle, counter-clockwise seen from outside ((v1 − v0) × (v2 − v0) points out).
using TriangleVertices = std::array<Vec3, 3>;

/// A capsule: the swept sphere of radius_um along the segment axis[0]–axis[1].
struct Capsule {
  std::array<Vec3, 2> axis;
  double radius_um = 0.0;  ///< >= 0
};

/// A face of a mesh obstacle, with what a primitive beside its rim needs of its neighbours
/// (contact.h, "Mesh obstacles"; obstacle_set.cpp finds them).
struct MeshFace {
  TriangleVertices vertices{};  ///< outward by their winding
  /// Per edge i (vertex i to vertex (i + 1) % 3): the unit direction from the edge into the
  /// neighbouring face across it, in that face's plane and perpendicular to the edge; zero on
  /// an open border.
  std::array<Vec3, 3> beyond{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  /// Per vertex: some edge at it, of any face, is a convex fold of the surface or a border
  /// (false: the surface is flat or concave all around it).
  std::array<bool, 3> sharp_vertex{true, true, true};
  /// The planes of the faces around this one (sharing a vertex) that fold away from it
  /// convexly, each as (n, c) with n · x = c and n its outward normal: a point behind this face
  /// but less deep behind one of them is nearer that side of the solid.
  std::vector<Vec4> folds;
};

struct PairGeometry {
  /// Weights over a's vertices (triangle: 3, segment: 2, obstacle: unused), summing to 1.
  Vec3 weights_a = Vec3::Zero();
  Vec3 weights_b = Vec3::Zero();
  Vec3 point_a = Vec3::Zero();  ///< on a's core (triangle, axis, obstacle surface)
  Vec3 point_b = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  ///< unit, from a to b
  bool used_epa = false;
};

/// The same contact seen from the other side.
inline PairGeometry swapped(const PairGeometry& g) {
  PairGeometry s = g;
  s.weights_a = g.weights_b;
  s.weights_b = g.weights_a;
  s.point_a = g.point_b;
  s.point_b = g.point_a;
  s.normal = -g.normal;
  return s;
}

/// Unit outward normal; zero for a degenerate triangle.
Vec3 outward_normal(const TriangleVertices& t);

/// True when x lies directly behind the triangle whose closest point to x is `closest`: the
/// orthogonal projection of x onto the plane is `closest` (within `lateral_tolerance`, relative
/// to the distance) and x is on the side opposite the unit outward normal. contact.h says why
/// only this counts as inside.
bool directly_behind(const Vec3& x, const Vec3& closest, const Vec3& outward,
                     double lateral_tolerance);

/// Σ w[i] v[i].
template <std::size_t N>
Vec3 interpolate(const std::array<Vec3, N>& v, const Vec3& w) {
  Vec3 x = Vec3::Zero();
  for (std::size_t i = 0; i < N; ++i) x += w[i] * v[i];
  return x;
}

}  // namespace filosim
