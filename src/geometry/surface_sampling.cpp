#include "geometry/surface_sampling.h"

#include <algorithm>
#include <cmath>

namespace filosim {

Vec3 surface_position(const Mat3X& positions, const Surface& surface, Eigen::Index t,
                      const Vec3& b) {
  return b[0] * positions.col(surface.triangles(0, t)) +
         b[1] * positions.col(surface.triangles(1, t)) +
         b[2] * positions.col(surface.triangles(2, t));
}

AreaSampler::AreaSampler(const Mat3X& positions, const Surface& surface)
    : positions_(positions), surface_(surface) {
  double sum = 0.0;
  for (Eigen::Index t = 0; t < surface.triangles.cols(); ++t) {
    const Vec3 a = positions.col(surface.triangles(0, t)),
               b = positions.col(surface.triangles(1, t)),
               c = positions.col(surface.triangles(2, t));
    sum += 0.5 * (b - a).cross(c - a).norm();
    cumulative_.push_back(sum);
  }
}

SurfacePoint AreaSampler::sample(RandomStream& random) const {
  const double target = random.uniform() * area();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), target);
  const Eigen::Index t = std::min<Eigen::Index>(it - cumulative_.begin(),
                                                static_cast<Eigen::Index>(cumulative_.size()) - 1);
  // Uniform in the triangle: fold the unit square's upper half back onto the lower.
  double u = random.uniform(), v = random.uniform();
  if (u + v > 1.0) {
    u = 1.0 - u;
    v = 1.0 - v;
  }
  SurfacePoint p;
  p.triangle = t;
  p.barycentric = Vec3(1.0 - u - v, u, v);
  p.position = surface_position(positions_, surface_, t, p.barycentric);
  return p;
}

std::optional<SurfacePoint> ray_exit(const Mat3X& positions, const Surface& surface,
                                     const Vec3& origin, const Vec3& direction) {
  std::optional<SurfacePoint> best;
  double best_s = 0.0;
  for (Eigen::Index t = 0; t < surface.triangles.cols(); ++t) {
    // Möller–Trumbore: origin + s d = a + u (b − a) + v (c − a).
    const Vec3 a = positions.col(surface.triangles(0, t));
    const Vec3 e1 = positions.col(surface.triangles(1, t)) - a;
    const Vec3 e2 = positions.col(surface.triangles(2, t)) - a;
    const Vec3 p = direction.cross(e2);
    const double det = e1.dot(p);
    if (det == 0.0) continue;
    const Vec3 q = origin - a;
    const double u = q.dot(p) / det;
    const Vec3 r = q.cross(e1);
    const double v = direction.dot(r) / det;
    const double s = e2.dot(r) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0 || !(s > 0.0)) continue;
    if (!best || s > best_s) {
      best_s = s;
      best = SurfacePoint{t, Vec3(1.0 - u - v, u, v), Vec3::Zero()};
      best->position = surface_position(positions, surface, t, best->barycentric);
    }
  }
  return best;
}

}  // namespace filosim
