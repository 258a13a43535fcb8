#include "collision/internal/exact_pairs.h"

#include <algorithm>
#include <array>

#include "collision/directional_depth.h"
#include "collision/internal/separation.h"
#include "geometry/closest_points.h"

namespace filosim {
namespace {

// Closest points closer than this, relative to the primitives' size, are taken as touching:
// their difference no longer has a reliable direction.
constexpr double kTouching = 1e-12;
// Exact closest points: a projection off the closest point by more than this (relative to the
// distance) is an edge or vertex region, not "directly behind".
constexpr double kLateral = 1e-9;
// A mesh face's closest point this near its rim, in barycentric terms, is on the rim: the
// closed forms put rim points there exactly, interior ones well inside.
constexpr double kOnRim = 1e-9;

double max_edge(const TriangleVertices& t) {
  return std::max({(t[1] - t[0]).norm(), (t[2] - t[1]).norm(), (t[0] - t[2]).norm()});
}

// Outward normals whose difference is shorter than this are alike: it has no reliable
// direction.
constexpr double kAlike = 1e-6;

// Closest points as for disjoint primitives (contact.h), for two triangles whose outward normals
// are alike and so have no bisector.
PairGeometry closest_pair(const TriangleVertices& a, const TriangleVertices& b,
                          const TriangleTriangleClosest& c) {
  PairGeometry g;
  g.weights_a = c.barycentric_a;
  g.weights_b = c.barycentric_b;
  g.point_a = interpolate(a, c.barycentric_a);
  g.point_b = interpolate(b, c.barycentric_b);
  const Vec3 d = g.point_b - g.point_a;
  const double dist = d.norm();
  if (!(dist > kTouching * std::max(max_edge(a), max_edge(b)))) {
    const Vec3 na = outward_normal(a);
    g.normal = na.squaredNorm() > 0.0 ? na : outward_normal(b);
    if (!(g.normal.squaredNorm() > 0.0)) g.normal = Vec3::UnitZ();  // both degenerate
    return g;
  }
  const bool inside = directly_behind(g.point_b, g.point_a, outward_normal(a), kLateral) ||
                      directly_behind(g.point_a, g.point_b, outward_normal(b), kLateral);
  g.normal = (inside ? -d : d) / dist;
  return g;
}

// Whether the closest point of a mesh face, at barycentric `w`, is on a rim where the surface
// folds away (or ends) and the primitive's point, at `offset` from it, is outside the mesh
// there: in front of the face and beyond the neighbour across each rim edge at that point. On
// a flat or concave rim the neighbour's plane covers the point, and a row along the offset
// would push it sideways, against the rows of the neighbours around it.
bool outside_beside_rim(const MeshFace& face, const Vec3& outward, const Vec3& w,
                        const Vec3& offset) {
  if (!(outward.dot(offset) > 0.0)) return false;
  std::array<int, 3> edges{};  // rim edges through the point
  int count = 0;
  for (int k = 0; k < 3; ++k) {
    if (w[k] < kOnRim) edges[count++] = (k + 1) % 3;  // the edge opposite vertex k
  }
  if (count == 0) return false;  // inside the face: its own row
  if (count == 2) {
    // At a vertex: the one whose weight is not zero.
    int vertex = 0;
    w.maxCoeff(&vertex);
    if (!face.sharp_vertex[static_cast<std::size_t>(vertex)]) return false;
  }
  for (int e = 0; e < count; ++e) {
    if (offset.dot(face.beyond[static_cast<std::size_t>(edges[e])]) > 0.0) return false;
  }
  return true;
}

// Whether the core's deepest point over the face, `depth` behind it, is less deep behind a
// face folding convexly away around it, or in front of it: that side is then nearer, or the
// point is outside there (the solid near a convex fold is the intersection of both sides), and
// that side's own row holds it. Near a box's edge a point just inside the side lies deep under
// the top too; the top's row read that depth and pushed it up through the top (0.5 µm into a
// wall's side under its top edge, it threw the body 0.5 µm down).
bool nearer_another_side(const MeshFace& face, const Vec3& point, double depth) {
  if (!(depth > 0.0)) return false;
  return std::any_of(face.folds.begin(), face.folds.end(), [&](const Vec4& plane) {
    return plane.w() - plane.head<3>().dot(point) < depth;  // its depth behind that side
  });
}

}  // namespace

std::optional<PairGeometry> triangle_pair(const TriangleVertices& a, const TriangleVertices& b,
                                          double alarm_um) {
  if (certainly_apart(a, b, alarm_um)) return std::nullopt;
  const auto c = closest_triangle_triangle(a[0], a[1], a[2], b[0], b[1], b[2]);
  if (!(c.distance < alarm_um)) return std::nullopt;
  const Vec3 m = outward_normal(a) - outward_normal(b);
  if (!(m.norm() > kAlike)) return closest_pair(a, b, c);
  PairGeometry g;
  g.normal = m.normalized();
  const DirectionalDepth d = directional_depth(a, b, g.normal);
  if (!d.found) return std::nullopt;
  g.weights_a = d.weights_a;
  g.weights_b = d.weights_b;
  g.point_a = d.point_a;
  g.point_b = d.point_b;
  return g;
}

std::optional<PairGeometry> core_mesh_face(std::span<const Vec3> core, double radius_um,
                                           const MeshFace& face, double alarm_um) {
  const TriangleVertices& v = face.vertices;
  const Vec3 outward = outward_normal(v);
  if (!(outward.squaredNorm() > 0.0)) return std::nullopt;  // no side: its neighbours carry it
  PairGeometry closest;
  double distance = 0.0;
  if (core.size() == 3) {
    const auto c = closest_triangle_triangle(core[0], core[1], core[2], v[0], v[1], v[2]);
    closest.weights_a = c.barycentric_a;
    closest.weights_b = c.barycentric_b;
    closest.point_a = c.p;
    closest.point_b = c.q;
    distance = c.distance;
  } else {
    const auto c = closest_segment_triangle(core[0], core[1], v[0], v[1], v[2]);
    closest.weights_a = Vec3(1.0 - c.s, c.s, 0.0);
    closest.weights_b = c.barycentric;
    closest.point_a = c.p;
    closest.point_b = c.q;
    distance = c.distance;
  }
  if (!(distance - radius_um < alarm_um)) return std::nullopt;

  // Where the core lies over the face (or under it, inside the mesh), the face's plane is the
  // obstacle's surface, and the core's lowest point above it gives the gap.
  std::optional<PairGeometry> row;
  double row_gap = 0.0;
  const DirectionalDepth over = directional_depth(core, v, -outward);
  if (over.found && !nearer_another_side(face, over.point_a, over.depth)) {
    row = PairGeometry{over.weights_a, over.weights_b, over.point_a, over.point_b, -outward};
    row_gap = -over.depth - radius_um;
  }
  if (distance > 0.0 && distance - radius_um < (row ? row_gap : alarm_um) &&
      outside_beside_rim(face, outward, closest.weights_b, closest.point_a - closest.point_b)) {
    closest.normal = (closest.point_b - closest.point_a) / distance;
    row = closest;
  }
  return row;
}

PairGeometry capsule_pair(const Capsule& a, const Capsule& b) {
  const auto c = closest_segment_segment(a.axis[0], a.axis[1], b.axis[0], b.axis[1]);
  PairGeometry g;
  g.weights_a = Vec3(1.0 - c.s, c.s, 0.0);
  g.weights_b = Vec3(1.0 - c.t, c.t, 0.0);
  g.point_a = (1.0 - c.s) * a.axis[0] + c.s * a.axis[1];
  g.point_b = (1.0 - c.t) * b.axis[0] + c.t * b.axis[1];
  const Vec3 d = g.point_b - g.point_a;
  const Vec3 da = a.axis[1] - a.axis[0], db = b.axis[1] - b.axis[0];
  const double scale = std::max({da.norm(), db.norm(), a.radius_um + b.radius_um});
  if (d.norm() > kTouching * scale) {
    g.normal = d.normalized();
    return g;
  }
  // Crossing axes: separating along the common perpendicular takes exactly r_a + r_b, on either
  // side; the side is fixed by a rule of the axes alone (largest component positive) so that
  // it does not depend on rounding.
  Vec3 n = da.cross(db);
  if (n.norm() > 1e-12 * da.norm() * db.norm()) {
    n.normalize();
    Eigen::Index largest = 0;
    n.cwiseAbs().maxCoeff(&largest);
    g.normal = n[largest] < 0.0 ? Vec3(-n) : n;
    return g;
  }
  // Parallel (or point-like) axes on one line: across it, towards b's middle where that says.
  const Vec3 axis = da.norm() > 0.0 ? da : db;
  const Vec3 towards_b = 0.5 * (b.axis[0] + b.axis[1] - a.axis[0] - a.axis[1]);
  n = axis.norm() > 0.0 ? Vec3(towards_b - towards_b.dot(axis) / axis.squaredNorm() * axis)
                        : towards_b;
  if (!(n.norm() > 1e-12 * scale)) n = axis.norm() > 0.0 ? axis.unitOrthogonal() : Vec3::UnitX();
  g.normal = n.normalized();
  return g;
}

}  // namespace filosim
