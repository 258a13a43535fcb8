#include "surface_audit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/closest_points.h"

namespace filosim::test {
namespace {

using Box = Eigen::AlignedBox3d;

Vec3 corner(const PlacedSurface& s, Eigen::Index t, int k) {
  return s.positions.col(s.surface.triangles(k, t));
}

Box triangle_box(const PlacedSurface& s, Eigen::Index t) {
  Box b(corner(s, t, 0));
  b.extend(corner(s, t, 1));
  b.extend(corner(s, t, 2));
  return b;
}

Box surface_box(const PlacedSurface& s) {
  Box b;
  for (int n : s.surface.nodes) b.extend(Vec3(s.positions.col(n)));
  return b;
}

Box grown(Box b, double margin) {
  b.min().array() -= margin;
  b.max().array() += margin;
  return b;
}

// The deepest node of `a` inside `b` (its distance to b's surface), 0 if none is inside.
double deepest_node_inside(const PlacedSurface& a, const PlacedSurface& b) {
  const Box box_b = surface_box(b);
  double depth = 0.0;
  for (int n : a.surface.nodes) {
    const Vec3 p = a.positions.col(n);
    if (box_b.contains(p) && inside(p, b)) depth = std::max(depth, distance_to_surface(p, b));
  }
  return depth;
}

}  // namespace

bool inside(const Vec3& p, const PlacedSurface& s) {
  // Van Oosterom–Strackee solid angle of each triangle seen from p; they sum to 4π inside.
  double total = 0.0;
  for (Eigen::Index t = 0; t < s.surface.triangles.cols(); ++t) {
    const Vec3 a = corner(s, t, 0) - p, b = corner(s, t, 1) - p, c = corner(s, t, 2) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  return total > 2.0 * std::numbers::pi;
}

double distance_to_surface(const Vec3& p, const PlacedSurface& s) {
  double d = std::numeric_limits<double>::infinity();
  for (Eigen::Index t = 0; t < s.surface.triangles.cols(); ++t) {
    d = std::min(
        d, closest_point_triangle(p, corner(s, t, 0), corner(s, t, 1), corner(s, t, 2)).distance);
  }
  return d;
}

double surface_gap_um(const PlacedSurface& a, const PlacedSurface& b) {
  const double depth = std::max(deepest_node_inside(a, b), deepest_node_inside(b, a));
  // Only triangles near the other surface can be closest; the margin only needs to exceed the
  // distances a test cares about.
  const double margin = 1.0;
  const Box near_a = grown(surface_box(b), margin), near_b = grown(surface_box(a), margin);
  std::vector<Eigen::Index> ta, tb;
  std::vector<Box> boxes_b;
  for (Eigen::Index t = 0; t < a.surface.triangles.cols(); ++t) {
    if (near_a.intersects(triangle_box(a, t))) ta.push_back(t);
  }
  for (Eigen::Index t = 0; t < b.surface.triangles.cols(); ++t) {
    if (near_b.intersects(triangle_box(b, t))) {
      tb.push_back(t);
      boxes_b.push_back(triangle_box(b, t));
    }
  }
  double gap = std::numeric_limits<double>::infinity();
  for (Eigen::Index i : ta) {
    const Box box = triangle_box(a, i);
    for (std::size_t j = 0; j < tb.size(); ++j) {
      if (box.exteriorDistance(boxes_b[j]) >= gap) continue;
      const Eigen::Index k = tb[j];
      gap =
          std::min(gap, closest_triangle_triangle(corner(a, i, 0), corner(a, i, 1), corner(a, i, 2),
                                                  corner(b, k, 0), corner(b, k, 1), corner(b, k, 2))
                            .distance);
    }
  }
  if (depth > 0.0 || gap == 0.0) return -depth;
  return gap;
}

double capsule_gap_um(const Mat3X& axis, double radius_um, const PlacedSurface& body) {
  double depth = -1.0;  // deepest axis node inside, < 0 if none
  for (Eigen::Index i = 0; i < axis.cols(); ++i) {
    const Vec3 p = axis.col(i);
    if (inside(p, body)) depth = std::max(depth, distance_to_surface(p, body));
  }
  if (depth >= 0.0) return -depth - radius_um;
  double gap = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i + 1 < axis.cols(); ++i) {
    for (Eigen::Index t = 0; t < body.surface.triangles.cols(); ++t) {
      gap = std::min(gap, closest_segment_triangle(axis.col(i), axis.col(i + 1), corner(body, t, 0),
                                                   corner(body, t, 1), corner(body, t, 2))
                              .distance);
    }
  }
  return gap - radius_um;
}

}  // namespace filosim::test
