#include "collision/internal/separation.h"

#include <algorithm>

namespace filosim {
namespace {

// The bounds are rounded to about 1e-16 of the coordinates, the narrowphase's distances alike;
// this margin on the reach is many orders above both at any scene's scale.
constexpr double kMargin = 1e-6;

// Whether every point is on one side of the plane through `triangle`, farther than `reach`.
bool beyond_plane(std::span<const Vec3> points, const TriangleVertices& triangle, double reach) {
  const Vec3 n = (triangle[1] - triangle[0]).cross(triangle[2] - triangle[0]);
  const double length = n.norm();
  if (!(length > 0.0)) return false;
  double lowest = n.dot(points[0] - triangle[0]), highest = lowest;
  for (const Vec3& p : points.subspan(1)) {
    const double h = n.dot(p - triangle[0]);
    lowest = std::min(lowest, h);
    highest = std::max(highest, h);
  }
  const double bound = reach * length;  // n is not normalised
  return lowest > bound || highest < -bound;
}

}  // namespace

bool certainly_apart(std::span<const Vec3> points, const TriangleVertices& triangle,
                     double reach_um) {
  const double reach = reach_um * (1.0 + kMargin);
  // The tight boxes: their distance bounds that of everything inside them.
  Vec3 lo = points[0], hi = points[0], centre = points[0];
  for (const Vec3& p : points.subspan(1)) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    centre += p;
  }
  const Vec3 t_lo = triangle[0].cwiseMin(triangle[1]).cwiseMin(triangle[2]);
  const Vec3 t_hi = triangle[0].cwiseMax(triangle[1]).cwiseMax(triangle[2]);
  const Vec3 gap = (t_lo - hi).cwiseMax(lo - t_hi).cwiseMax(0.0);
  if (gap.squaredNorm() > reach * reach) return true;
  // The projections on the line between the centroids: most pairs a box test keeps lie side by
  // side along a surface, diagonally to the axes.
  centre /= static_cast<double>(points.size());
  const Vec3 d = (triangle[0] + triangle[1] + triangle[2]) / 3.0 - centre;
  const double d_length = d.norm();
  if (d_length > 0.0) {
    double farthest = d.dot(points[0]);
    for (const Vec3& p : points.subspan(1)) farthest = std::max(farthest, d.dot(p));
    const double nearest = std::min({d.dot(triangle[0]), d.dot(triangle[1]), d.dot(triangle[2])});
    if (nearest - farthest > reach * d_length) return true;
  }
  // Either triangle's plane with the other side's points wholly beyond it.
  if (beyond_plane(points, triangle, reach)) return true;
  if (points.size() != 3) return false;
  const TriangleVertices own{points[0], points[1], points[2]};
  return beyond_plane(triangle, own, reach);
}

}  // namespace filosim
