#include "support/audit_geometry.h"

#include <algorithm>
#include <cmath>

namespace filosim::test {

namespace {

// Six times the signed volume of (a, b, c, d).
double volume6(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).cross(c - a).dot(d - a);
}

}  // namespace

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  const double s = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + s * d - p).norm();
}

double point_triangle_distance(const Vec3& p, const Vec3& t0, const Vec3& t1, const Vec3& t2) {
  const Vec3 n = (t1 - t0).cross(t2 - t0);
  const double nn = n.squaredNorm();
  const double edges =
      std::min({point_segment_distance(p, t0, t1), point_segment_distance(p, t1, t2),
                point_segment_distance(p, t2, t0)});
  if (!(nn > 1e-30 * std::pow((t1 - t0).squaredNorm() + (t2 - t0).squaredNorm(), 2))) {
    return edges;
  }
  const Vec3 q = p - n * ((p - t0).dot(n) / nn);
  // The projection is inside when it sees every edge on the same side as the normal.
  const bool inside = (t1 - t0).cross(q - t0).dot(n) >= 0.0 &&
                      (t2 - t1).cross(q - t1).dot(n) >= 0.0 &&
                      (t0 - t2).cross(q - t2).dot(n) >= 0.0;
  return inside ? std::min(edges, (p - q).norm()) : edges;
}

double segment_segment_distance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  double best = std::min({point_segment_distance(a0, b0, b1), point_segment_distance(a1, b0, b1),
                          point_segment_distance(b0, a0, a1), point_segment_distance(b1, a0, a1)});
  // An interior pair is closest only where the common perpendicular meets both interiors.
  const Vec3 u = a1 - a0, v = b1 - b0, w = a0 - b0;
  const double uu = u.dot(u), uv = u.dot(v), vv = v.dot(v), uw = u.dot(w), vw = v.dot(w);
  const double det = uu * vv - uv * uv;
  if (det > 1e-14 * uu * vv) {
    const double s = (uv * vw - vv * uw) / det;
    const double t = (uu * vw - uv * uw) / det;
    if (s > 0.0 && s < 1.0 && t > 0.0 && t < 1.0) {
      best = std::min(best, (a0 + s * u - b0 - t * v).norm());
    }
  }
  return best;
}

bool segment_crosses_triangle(const Vec3& a0, const Vec3& a1, const Vec3& t0, const Vec3& t1,
                              const Vec3& t2) {
  const double v0 = volume6(t0, t1, t2, a0), v1 = volume6(t0, t1, t2, a1);
  if ((v0 > 0.0 && v1 > 0.0) || (v0 < 0.0 && v1 < 0.0) || (v0 == 0.0 && v1 == 0.0)) return false;
  // The segment's line passes through the triangle when it sees the three edges turning the
  // same way.
  const double e0 = volume6(a0, a1, t0, t1), e1 = volume6(a0, a1, t1, t2),
               e2 = volume6(a0, a1, t2, t0);
  return (e0 >= 0.0 && e1 >= 0.0 && e2 >= 0.0) || (e0 <= 0.0 && e1 <= 0.0 && e2 <= 0.0);
}

double segment_triangle_distance(const Vec3& a0, const Vec3& a1, const Vec3& t0, const Vec3& t1,
                                 const Vec3& t2) {
  if (segment_crosses_triangle(a0, a1, t0, t1, t2)) return 0.0;
  return std::min({point_triangle_distance(a0, t0, t1, t2), point_triangle_distance(a1, t0, t1, t2),
                   segment_segment_distance(a0, a1, t0, t1),
                   segment_segment_distance(a0, a1, t1, t2),
                   segment_segment_distance(a0, a1, t2, t0)});
}

double triangle_triangle_distance(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0,
                                  const Vec3& b1, const Vec3& b2) {
  return std::min(
      {segment_triangle_distance(a0, a1, b0, b1, b2), segment_triangle_distance(a1, a2, b0, b1, b2),
       segment_triangle_distance(a2, a0, b0, b1, b2), segment_triangle_distance(b0, b1, a0, a1, a2),
       segment_triangle_distance(b1, b2, a0, a1, a2),
       segment_triangle_distance(b2, b0, a0, a1, a2)});
}

bool point_in_tetrahedron(const Vec3& p, const Vec3& x0, const Vec3& x1, const Vec3& x2,
                          const Vec3& x3) {
  const double v = volume6(x0, x1, x2, x3);
  const double slack = -1e-12 * std::abs(v);
  // Replacing each vertex by p keeps the orientation's sign exactly when p is inside.
  const double s = v < 0.0 ? -1.0 : 1.0;
  return s * volume6(p, x1, x2, x3) >= slack && s * volume6(x0, p, x2, x3) >= slack &&
         s * volume6(x0, x1, p, x3) >= slack && s * volume6(x0, x1, x2, p) >= slack;
}

}  // namespace filosim::test
