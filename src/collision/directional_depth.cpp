#include "collision/directional_depth.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace filosim {
namespace {

using Vec2 = Eigen::Vector2d;

constexpr double kInsideTolerance = 1e-12;  // barycentric / edge parameters, dimensionless

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Barycentric coordinates of q in the 2D triangle p; false when outside or degenerate.
bool inside_triangle_2d(const Vec2 (&p)[3], const Vec2& q, Vec3* bary) {
  const Vec2 e1 = p[1] - p[0], e2 = p[2] - p[0], d = q - p[0];
  const double det = cross2(e1, e2);
  if (!(std::abs(det) > 1e-14 * (e1.squaredNorm() + e2.squaredNorm()))) return false;
  const double l1 = cross2(d, e2) / det, l2 = cross2(e1, d) / det;
  Vec3 l(1.0 - l1 - l2, l1, l2);
  if (l.minCoeff() < -kInsideTolerance) return false;
  l = l.cwiseMax(0.0);
  *bary = l / l.sum();
  return true;
}

// a0 + s (a1 − a0) = b0 + t (b1 − b0) with s, t in [0, 1]; false when parallel or apart.
bool edges_cross_2d(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1, double* s,
                    double* t) {
  const Vec2 ea = a1 - a0, eb = b1 - b0, r = b0 - a0;
  const double det = cross2(ea, eb);
  if (!(std::abs(det) > 1e-14 * ea.norm() * eb.norm())) return false;
  const double ss = cross2(r, eb) / det, tt = cross2(r, ea) / det;
  const double lo = -kInsideTolerance, hi = 1.0 + kInsideTolerance;
  if (ss < lo || ss > hi || tt < lo || tt > hi) return false;
  *s = std::clamp(ss, 0.0, 1.0);
  *t = std::clamp(tt, 0.0, 1.0);
  return true;
}

struct Projection {
  Vec2 xy[3];
  int count = 0;
};

Projection project(std::span<const Vec3> p, const Vec3& u, const Vec3& v) {
  Projection out;
  out.count = static_cast<int>(p.size());
  for (int i = 0; i < out.count; ++i) out.xy[i] = Vec2(u.dot(p[i]), v.dot(p[i]));
  return out;
}

Vec3 combine(std::span<const Vec3> p, const Vec3& w) {
  Vec3 x = Vec3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) x += w[i] * p[i];
  return x;
}

class DepthSearch {
 public:
  DepthSearch(std::span<const Vec3> a, std::span<const Vec3> b, const Vec3& n)
      : a_(a), b_(b), n_(n) {}

  void offer(const Vec3& wa, const Vec3& wb) {
    const Vec3 x = combine(a_, wa), y = combine(b_, wb);
    const double s = n_.dot(x - y);
    if (best_.found && !(s > best_.depth)) return;
    best_ = {true, s, wa, wb, x, y};
  }
  const DirectionalDepth& best() const { return best_; }

 private:
  std::span<const Vec3> a_, b_;
  Vec3 n_;
  DirectionalDepth best_;
};

// Vertices of `points` whose projection falls inside the projected triangle `tri`.
template <class Offer>
void vertices_inside(const Projection& points, const Projection& tri, const Offer& offer) {
  if (tri.count != 3) return;
  for (int i = 0; i < points.count; ++i) {
    Vec3 bary;
    if (inside_triangle_2d(tri.xy, points.xy[i], &bary)) offer(i, bary);
  }
}

}  // namespace

DirectionalDepth directional_depth(std::span<const Vec3> a, std::span<const Vec3> b,
                                   const Vec3& n) {
  assert((a.size() == 2 || a.size() == 3) && (b.size() == 2 || b.size() == 3));
  const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
  const Projection pa = project(a, u, v), pb = project(b, u, v);
  DepthSearch search(a, b, n);
  vertices_inside(pb, pa, [&](int j, const Vec3& bary) { search.offer(bary, Vec3::Unit(j)); });
  vertices_inside(pa, pb, [&](int i, const Vec3& bary) { search.offer(Vec3::Unit(i), bary); });
  const int edges_a = pa.count == 2 ? 1 : 3, edges_b = pb.count == 2 ? 1 : 3;
  for (int i = 0; i < edges_a; ++i) {
    const int i1 = (i + 1) % pa.count;
    for (int j = 0; j < edges_b; ++j) {
      const int j1 = (j + 1) % pb.count;
      double s = 0.0, t = 0.0;
      if (!edges_cross_2d(pa.xy[i], pa.xy[i1], pb.xy[j], pb.xy[j1], &s, &t)) continue;
      Vec3 wa = Vec3::Zero(), wb = Vec3::Zero();
      wa[i] = 1.0 - s;
      wa[i1] += s;
      wb[j] = 1.0 - t;
      wb[j1] += t;
      search.offer(wa, wb);
    }
  }
  return search.best();
}

}  // namespace filosim
