#include "oracle.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace filosim::oracle {
namespace {

Closest swap_sides(Closest c) {
  std::swap(c.p, c.q);
  return c;
}

void keep_closer(const Closest& c, Closest* best) {
  if (c.distance < best->distance) *best = c;
}

// Where the segment passes through the (closed) triangle, if it does.
bool segment_through(const Vec3& a0, const Vec3& a1, const Triangle& t, Vec3* x) {
  const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
  const double h0 = n.dot(a0 - t[0]), h1 = n.dot(a1 - t[0]);
  if (h0 * h1 > 0.0 || h0 == h1) return false;  // one side, or in the plane (edges cover it)
  *x = a0 + h0 / (h0 - h1) * (a1 - a0);
  for (int i = 0; i < 3; ++i) {
    const Vec3& u = t[i];
    const Vec3& v = t[(i + 1) % 3];
    if (n.dot((v - u).cross(*x - u)) < 0.0) return false;
  }
  return true;
}

}  // namespace

Closest point_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  const Vec3 q = a + t * d;
  return {(p - q).norm(), p, q};
}

Closest point_triangle(const Vec3& p, const Triangle& t) {
  Closest best{INFINITY, p, p};
  for (int i = 0; i < 3; ++i) keep_closer(point_segment(p, t[i], t[(i + 1) % 3]), &best);
  // The face: the projection, when it falls inside.
  const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
  const Vec3 x = p - n.dot(p - t[0]) * n;
  bool inside = true;
  for (int i = 0; i < 3; ++i) {
    inside = inside && n.dot((t[(i + 1) % 3] - t[i]).cross(x - t[i])) >= 0.0;
  }
  if (inside) keep_closer({(p - x).norm(), p, x}, &best);
  return best;
}

Closest segment_segment(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  // The minimum of a convex quadratic over the unit square: inside, or on one of its edges.
  Closest best = point_segment(a0, b0, b1);
  keep_closer(point_segment(a1, b0, b1), &best);
  keep_closer(swap_sides(point_segment(b0, a0, a1)), &best);
  keep_closer(swap_sides(point_segment(b1, a0, a1)), &best);
  const Vec3 u = a1 - a0, v = b1 - b0, w = a0 - b0;
  const double a = u.dot(u), b = u.dot(v), c = v.dot(v), d = u.dot(w), e = v.dot(w);
  const double det = a * c - b * b;
  if (det > 1e-12 * a * c) {
    const double s = (b * e - c * d) / det, t = (a * e - b * d) / det;
    if (s > 0.0 && s < 1.0 && t > 0.0 && t < 1.0) {
      const Vec3 p = a0 + s * u, q = b0 + t * v;
      keep_closer({(p - q).norm(), p, q}, &best);
    }
  }
  return best;
}

Closest segment_triangle(const Vec3& a0, const Vec3& a1, const Triangle& t) {
  Vec3 x;
  if (segment_through(a0, a1, t, &x)) return {0.0, x, x};
  Closest best = point_triangle(a0, t);
  keep_closer(point_triangle(a1, t), &best);
  for (int i = 0; i < 3; ++i) keep_closer(segment_segment(a0, a1, t[i], t[(i + 1) % 3]), &best);
  return best;
}

Closest triangle_triangle(const Triangle& a, const Triangle& b) {
  Closest best{INFINITY, a[0], b[0]};
  for (int i = 0; i < 3; ++i) {
    keep_closer(segment_triangle(a[i], a[(i + 1) % 3], b), &best);
    keep_closer(swap_sides(segment_triangle(b[i], b[(i + 1) % 3], a)), &best);
  }
  return best;
}

AlongDirection gap_along(const Triangle& a, const Triangle& b, const Vec3& n) {
  // Coordinates (u, w) in the plane normal to n, and the height along n.
  const Vec3 u = n.unitOrthogonal(), w = n.cross(u);
  using P2 = Eigen::Vector2d;
  const auto flat = [&](const Vec3& x) { return P2(u.dot(x), w.dot(x)); };
  // Height of triangle t along n over the plane point q (t's plane must not contain n).
  const auto height = [&](const Triangle& t, const P2& q) {
    const P2 t0 = flat(t[0]), t1 = flat(t[1]), t2 = flat(t[2]);
    Eigen::Matrix2d m;
    m << t1 - t0, t2 - t0;
    const P2 st = m.colPivHouseholderQr().solve(q - t0);
    return n.dot(t[0]) + st[0] * n.dot(t[1] - t[0]) + st[1] * n.dot(t[2] - t[0]);
  };
  std::vector<P2> poly = {flat(a[0]), flat(a[1]), flat(a[2])};
  std::array<P2, 3> clip = {flat(b[0]), flat(b[1]), flat(b[2])};
  // Counter-clockwise clip polygon.
  const auto cross2 = [](const P2& x, const P2& y) { return x[0] * y[1] - x[1] * y[0]; };
  if (cross2(clip[1] - clip[0], clip[2] - clip[0]) < 0) std::swap(clip[1], clip[2]);
  for (int e = 0; e < 3 && !poly.empty(); ++e) {
    const P2 p0 = clip[static_cast<std::size_t>(e)],
             p1 = clip[static_cast<std::size_t>((e + 1) % 3)];
    const auto side = [&](const P2& x) { return cross2(p1 - p0, x - p0); };
    std::vector<P2> next;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const P2 x = poly[i], y = poly[(i + 1) % poly.size()];
      const double sx = side(x), sy = side(y);
      if (sx >= 0) next.push_back(x);
      if ((sx >= 0) != (sy >= 0)) next.push_back(x + sx / (sx - sy) * (y - x));
    }
    poly = std::move(next);
  }
  AlongDirection out;
  if (poly.empty()) return out;
  out.found = true;
  out.gap = INFINITY;
  for (const P2& q : poly) out.gap = std::min(out.gap, height(b, q) - height(a, q));
  return out;
}

}  // namespace filosim::oracle
