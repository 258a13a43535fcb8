#include "collision/internal/plane_pairs.h"

#include <algorithm>
#include <cmath>
#include <span>

namespace filosim {
namespace {

// Vertices within this of the lowest (relative to the primitive's size) share the contact, so
// a primitive lying flat on the plane is held at its middle rather than at an arbitrary corner.
constexpr double kEquallyLow = 1e-12;

PairGeometry lowest_point(std::span<const Vec3> v, const Plane& plane) {
  double lowest = plane.height(v[0]), size = 0.0;
  for (const Vec3& x : v) {
    lowest = std::min(lowest, plane.height(x));
    size = std::max(size, (x - v[0]).norm());
  }
  PairGeometry g;
  int count = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (plane.height(v[i]) <= lowest + kEquallyLow * size) {
      g.weights_a[static_cast<Eigen::Index>(i)] = 1.0;
      ++count;
    }
  }
  g.weights_a /= count;
  for (std::size_t i = 0; i < v.size(); ++i)
    g.point_a += g.weights_a[static_cast<Eigen::Index>(i)] * v[i];
  g.point_b = g.point_a - plane.height(g.point_a) * plane.normal;
  g.normal = -plane.normal;
  return g;
}

}  // namespace

PairGeometry triangle_plane(const TriangleVertices& triangle, const Plane& plane) {
  return lowest_point(triangle, plane);
}

PairGeometry capsule_plane(const Capsule& capsule, const Plane& plane) {
  return lowest_point(capsule.axis, plane);
}

}  // namespace filosim
