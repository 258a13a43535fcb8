#include "geometry/obstacle_distance.h"

#include <algorithm>
#include <cmath>

namespace filosim {

AnalyticObstacle AnalyticObstacle::half_space(const Vec3& point, const Vec3& outward_normal) {
  AnalyticObstacle o;
  o.kind_ = Kind::half_space;
  o.a_ = point;
  o.b_ = outward_normal.normalized();
  return o;
}

AnalyticObstacle AnalyticObstacle::box(const Vec3& center, const Vec3& half_extents) {
  AnalyticObstacle o;
  o.kind_ = Kind::box;
  o.a_ = center;
  o.b_ = half_extents;
  return o;
}

AnalyticObstacle AnalyticObstacle::ball(const Vec3& center, double radius) {
  AnalyticObstacle o;
  o.kind_ = Kind::ball;
  o.a_ = center;
  o.radius_ = radius;
  return o;
}

double AnalyticObstacle::signed_distance(const Vec3& p) const {
  switch (kind_) {
    case Kind::half_space: return b_.dot(p - a_);
    case Kind::box: {
      const Vec3 q = (p - a_).cwiseAbs() - b_;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case Kind::ball: return (p - a_).norm() - radius_;
  }
  return 0.0;
}

double chain_obstacle_gap(const Mat3X& nodes, double radius, const AnalyticObstacle& obstacle) {
  // 80 golden-section steps shrink the bracket by 0.618^80 ≈ 2e-17: the segment's parameter to
  // double precision.
  constexpr int kSteps = 80;
  const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double best = obstacle.signed_distance(nodes.col(0));
  for (Eigen::Index s = 0; s + 1 < nodes.cols(); ++s) {
    const Vec3 p = nodes.col(s), q = nodes.col(s + 1);
    const auto f = [&](double t) { return obstacle.signed_distance(p + t * (q - p)); };
    double lo = 0.0, hi = 1.0;
    double t1 = hi - inv_phi * (hi - lo), t2 = lo + inv_phi * (hi - lo);
    double f1 = f(t1), f2 = f(t2);
    for (int k = 0; k < kSteps; ++k) {
      if (f1 < f2) {
        hi = t2;
        t2 = t1;
        f2 = f1;
        t1 = hi - inv_phi * (hi - lo);
        f1 = f(t1);
      } else {
        lo = t1;
        t1 = t2;
        f1 = f2;
        t2 = lo + inv_phi * (hi - lo);
        f2 = f(t2);
      }
    }
    best = std::min({best, f1, f2, f(1.0)});
  }
  return best - radius;
}

std::optional<AnalyticObstacle> analytic_obstacle(const ObstacleSpec& spec) {
  switch (spec.shape) {
    case ObstacleShape::plane: return AnalyticObstacle::half_space(spec.point_um, spec.normal);
    case ObstacleShape::box: return AnalyticObstacle::box(spec.center_um, spec.half_extents_um);
    case ObstacleShape::sphere: return AnalyticObstacle::ball(spec.center_um, spec.radius_um);
    case ObstacleShape::mesh:
    case ObstacleShape::bullet: return std::nullopt;
  }
  return std::nullopt;
}

std::vector<AnalyticObstacle> domain_walls(const Vec3& domain_min, const Vec3& domain_max) {
  std::vector<AnalyticObstacle> walls;
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 e = Vec3::Unit(axis);
    // The solid beyond each face: its outward normal points back into the domain.
    walls.push_back(AnalyticObstacle::half_space(domain_min, e));
    walls.push_back(AnalyticObstacle::half_space(domain_max, -e));
  }
  return walls;
}

}  // namespace filosim
