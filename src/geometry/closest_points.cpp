#include "geometry/closest_points.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace filosim {
namespace {

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

// Where segment (a0, a1) crosses the triangle's interior or boundary, if it does (Möller–
// Trumbore with the segment parameter restricted to [0, 1]). Coplanar segments are left to the
// edge tests, which then find distance 0 wherever they touch.
bool segment_hits_triangle(const Vec3& a0, const Vec3& a1, const Vec3& t0, const Vec3& t1,
                           const Vec3& t2, double* s_out, Vec3* bary_out) {
  const Vec3 d = a1 - a0;
  const Vec3 e1 = t1 - t0, e2 = t2 - t0;
  const Vec3 pv = d.cross(e2);
  const double det = e1.dot(pv);
  const double scale = e1.norm() * e2.norm() * d.norm();
  if (!(std::abs(det) > 1e-14 * scale)) return false;  // parallel or degenerate
  const double inv = 1.0 / det;
  const Vec3 tv = a0 - t0;
  const double u = tv.dot(pv) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const Vec3 qv = tv.cross(e1);
  const double v = d.dot(qv) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  const double s = e2.dot(qv) * inv;
  if (s < 0.0 || s > 1.0) return false;
  *s_out = s;
  *bary_out = Vec3(1.0 - u - v, u, v);
  return true;
}

}  // namespace

SegmentSegmentClosest closest_segment_segment(const Vec3& a0, const Vec3& a1, const Vec3& b0,
                                              const Vec3& b1) {
  const Vec3 d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  // Lengths below this (relative to the configuration's size) count as points.
  const double tiny = 1e-30 * std::max({1.0, a, e, r.squaredNorm()});
  double s = 0.0, t = 0.0;
  if (a <= tiny && e <= tiny) {
    s = t = 0.0;
  } else if (a <= tiny) {
    s = 0.0;
    t = clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e <= tiny) {
      t = 0.0;
      s = clamp01(-c / a);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // >= 0, 0 when parallel
      s = denom > 1e-14 * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = clamp01(-c / a);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((b - c) / a);
      }
    }
  }
  SegmentSegmentClosest out;
  out.s = s;
  out.t = t;
  out.p = a0 + s * d1;
  out.q = b0 + t * d2;
  out.distance = (out.p - out.q).norm();
  return out;
}

PointTriangleClosest closest_point_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                            const Vec3& c) {
  // Voronoi regions of the vertices, edges and face, in that order.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  PointTriangleClosest out;
  const auto finish = [&](double u, double v, double w) {
    out.barycentric = Vec3(u, v, w);
    out.point = u * a + v * b + w * c;
    out.distance = (p - out.point).norm();
    return out;
  };
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return finish(1, 0, 0);
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return finish(0, 1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return finish(1 - v, v, 0);
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return finish(0, 0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return finish(1 - w, 0, w);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return finish(0, 1 - w, w);
  }
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0.0)) {
    // A degenerate (zero-area) triangle: the closest of its three edges.
    const auto e0 = closest_segment_segment(p, p, a, b);
    const auto e1 = closest_segment_segment(p, p, b, c);
    const auto e2 = closest_segment_segment(p, p, c, a);
    if (e0.distance <= e1.distance && e0.distance <= e2.distance) {
      return finish(1 - e0.t, e0.t, 0);
    }
    if (e1.distance <= e2.distance) return finish(0, 1 - e1.t, e1.t);
    return finish(e2.t, 0, 1 - e2.t);
  }
  const double v = vb / denom, w = vc / denom;
  return finish(1.0 - v - w, v, w);
}

namespace {

// closest_segment_triangle with the closest points of the segment's ends on the triangle given
// (ends(e) for end e), which closest_triangle_triangle computes once per vertex rather than
// once per edge through it.
template <class Ends>
SegmentTriangleClosest segment_triangle(const Vec3& a0, const Vec3& a1, const Vec3& t0,
                                        const Vec3& t1, const Vec3& t2, const Ends& ends) {
  SegmentTriangleClosest best;
  double s = 0.0;
  Vec3 bary;
  if (segment_hits_triangle(a0, a1, t0, t1, t2, &s, &bary)) {
    best.s = s;
    best.barycentric = bary;
    best.p = a0 + s * (a1 - a0);
    best.q = bary[0] * t0 + bary[1] * t1 + bary[2] * t2;
    best.distance = 0.0;
    return best;
  }
  best.distance = std::numeric_limits<double>::infinity();
  // Otherwise the minimum is attained at a segment endpoint against the face, or between the
  // segment and one of the triangle's edges.
  for (int end = 0; end < 2; ++end) {
    const Vec3& p = end == 0 ? a0 : a1;
    const PointTriangleClosest& c = ends(end);
    if (c.distance < best.distance) {
      best.s = end;
      best.barycentric = c.barycentric;
      best.p = p;
      best.q = c.point;
      best.distance = c.distance;
    }
  }
  const std::array<const Vec3*, 3> v = {&t0, &t1, &t2};
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const auto c = closest_segment_segment(a0, a1, *v[i], *v[j]);
    if (c.distance < best.distance) {
      best.s = c.s;
      best.barycentric = Vec3::Zero();
      best.barycentric[i] = 1.0 - c.t;
      best.barycentric[j] = c.t;
      best.p = c.p;
      best.q = c.q;
      best.distance = c.distance;
    }
  }
  return best;
}

}  // namespace

SegmentTriangleClosest closest_segment_triangle(const Vec3& a0, const Vec3& a1, const Vec3& t0,
                                                const Vec3& t1, const Vec3& t2) {
  PointTriangleClosest c;
  return segment_triangle(a0, a1, t0, t1, t2, [&](int end) -> const PointTriangleClosest& {
    c = closest_point_triangle(end == 0 ? a0 : a1, t0, t1, t2);
    return c;
  });
}

TriangleTriangleClosest closest_triangle_triangle(const Vec3& a0, const Vec3& a1, const Vec3& a2,
                                                  const Vec3& b0, const Vec3& b1, const Vec3& b2) {
  const std::array<const Vec3*, 3> a = {&a0, &a1, &a2};
  const std::array<const Vec3*, 3> b = {&b0, &b1, &b2};
  // Each vertex against the other triangle, once: it ends two edges.
  std::array<PointTriangleClosest, 3> a_on_b, b_on_a;
  for (int i = 0; i < 3; ++i) {
    a_on_b[i] = closest_point_triangle(*a[i], b0, b1, b2);
    b_on_a[i] = closest_point_triangle(*b[i], a0, a1, a2);
  }
  TriangleTriangleClosest best;
  best.distance = std::numeric_limits<double>::infinity();
  // Edges of one triangle against the other triangle cover intersections, edge–edge and
  // vertex–face closest pairs: the minimum of two triangles' distance is always among them.
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const auto ends_of = [i, j](const std::array<PointTriangleClosest, 3>& on) {
      return [&on, i, j](int end) -> const PointTriangleClosest& { return on[end == 0 ? i : j]; };
    };
    const auto ea = segment_triangle(*a[i], *a[j], b0, b1, b2, ends_of(a_on_b));
    if (ea.distance < best.distance) {
      best.barycentric_a = Vec3::Zero();
      best.barycentric_a[i] = 1.0 - ea.s;
      best.barycentric_a[j] = ea.s;
      best.barycentric_b = ea.barycentric;
      best.p = ea.p;
      best.q = ea.q;
      best.distance = ea.distance;
    }
    const auto eb = segment_triangle(*b[i], *b[j], a0, a1, a2, ends_of(b_on_a));
    if (eb.distance < best.distance) {
      best.barycentric_b = Vec3::Zero();
      best.barycentric_b[i] = 1.0 - eb.s;
      best.barycentric_b[j] = eb.s;
      best.barycentric_a = eb.barycentric;
      best.p = eb.q;
      best.q = eb.p;
      best.distance = eb.distance;
    }
  }
  return best;
}

}  // namespace filosim
