#include "rigid/body_hull.h"

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace filosim::rigid {
namespace {

// Distance below the hull of each point: for a point inside a convex polytope the distance to
// its boundary is the smallest distance to a facet plane.
double deepest_below_hull(const btConvexHullComputer& hull, const std::vector<Vec3>& points) {
  std::vector<std::pair<Vec3, double>> planes;  // outward normal n, offset d: n·x <= d inside
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* e0 = &hull.edges[hull.faces[f]];
    const btConvexHullComputer::Edge* e1 = e0->getNextEdgeOfFace();
    const btConvexHullComputer::Edge* e2 = e1->getNextEdgeOfFace();
    const auto vertex = [&](int i) {
      const btVector3& v = hull.vertices[i];
      return Vec3(v.x(), v.y(), v.z());
    };
    const Vec3 a = vertex(e0->getSourceVertex()), b = vertex(e1->getSourceVertex()),
               c = vertex(e2->getSourceVertex());
    Vec3 n = (b - a).cross(c - a);
    if (n.norm() == 0.0) continue;
    n.normalize();
    planes.emplace_back(n, n.dot(a));
  }
  double deepest = 0.0;
  for (const Vec3& p : points) {
    double below = std::numeric_limits<double>::infinity();
    for (const auto& [n, d] : planes) below = std::min(below, d - n.dot(p));
    deepest = std::max(deepest, below);
  }
  return deepest;
}

}  // namespace

BodyHull make_body_hull(const CellGeometry& cell, const Eigen::Isometry3d& to_body,
                        double margin_um) {
  std::vector<Vec3> points;
  points.reserve(cell.surface.nodes.size());
  for (int n : cell.surface.nodes)
    points.push_back(to_body * Vec3(cell.mesh.rest_positions.col(n)));
  btConvexHullComputer hull;
  hull.compute(points.front().data(), static_cast<int>(sizeof(Vec3)),
               static_cast<int>(points.size()), 0.0, 0.0);
  BodyHull out;
  out.shape = std::make_unique<btConvexHullShape>();
  for (int i = 0; i < hull.vertices.size(); ++i) out.shape->addPoint(hull.vertices[i], false);
  out.shape->recalcLocalAabb();
  out.shape->setMargin(margin_um);
  out.hull_vertices = hull.vertices.size();
  out.concavity_um = deepest_below_hull(hull, points);
  return out;
}

}  // namespace filosim::rigid
