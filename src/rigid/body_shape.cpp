#include "rigid/body_shape.h"

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <HACD/hacdHACD.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <limits>
#include <map>

namespace filosim::rigid {
namespace {

// The hull of `points` and how far the deepest of them lies below it: for a point inside a
// convex polytope the distance to its boundary is the smallest distance to a facet plane.
struct Hull {
  std::vector<Vec3> vertices;
  double deepest_um = 0.0;
};

Hull hull_of(const std::vector<Vec3>& points) {
  btConvexHullComputer c;
  c.compute(points.front().data(), static_cast<int>(sizeof(Vec3)), static_cast<int>(points.size()),
            0.0, 0.0);
  Hull out;
  for (int i = 0; i < c.vertices.size(); ++i) {
    out.vertices.emplace_back(c.vertices[i].x(), c.vertices[i].y(), c.vertices[i].z());
  }
  std::vector<std::pair<Vec3, double>> planes;  // outward normal n, offset d: n·x <= d inside
  for (int f = 0; f < c.faces.size(); ++f) {
    const btConvexHullComputer::Edge* e0 = &c.edges[c.faces[f]];
    const btConvexHullComputer::Edge* e1 = e0->getNextEdgeOfFace();
    const btConvexHullComputer::Edge* e2 = e1->getNextEdgeOfFace();
    const Vec3 a = out.vertices[static_cast<std::size_t>(e0->getSourceVertex())];
    const Vec3 b = out.vertices[static_cast<std::size_t>(e1->getSourceVertex())];
    const Vec3 d = out.vertices[static_cast<std::size_t>(e2->getSourceVertex())];
    Vec3 n = (b - a).cross(d - a);
    if (n.norm() == 0.0) continue;
    n.normalize();
    planes.emplace_back(n, n.dot(a));
  }
  for (const Vec3& p : points) {
    double below = std::numeric_limits<double>::infinity();
    for (const auto& [n, d] : planes) below = std::min(below, d - n.dot(p));
    out.deepest_um = std::max(out.deepest_um, below);
  }
  return out;
}

std::unique_ptr<btConvexHullShape> shape_of(const Hull& h, double margin_um) {
  auto shape = std::make_unique<btConvexHullShape>();
  for (const Vec3& v : h.vertices) shape->addPoint(btVector3(v.x(), v.y(), v.z()), false);
  shape->recalcLocalAabb();
  shape->setMargin(margin_um);
  return shape;
}

// HACD's partition of the boundary triangles into patches, each patch's nodes.
std::vector<std::vector<Vec3>> patches(const std::vector<Vec3>& nodes, const Mat3Xi& triangles,
                                       double concavity_um) {
  std::vector<HACD::Vec3<HACD::Real>> points;
  for (const Vec3& p : nodes) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<HACD::Vec3<long>> tris;
  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    tris.emplace_back(triangles(0, t), triangles(1, t), triangles(2, t));
  }
  Vec3 lo = nodes.front(), hi = nodes.front();
  for (const Vec3& p : nodes) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  HACD::HACD hacd;
  hacd.SetPoints(points.data());
  hacd.SetNPoints(points.size());
  hacd.SetTriangles(tris.data());
  hacd.SetNTriangles(tris.size());
  hacd.SetNClusters(1);
  hacd.SetNVerticesPerCH(64);
  hacd.SetCompacityWeight(0.1);
  hacd.SetVolumeWeight(0.0);
  // HACD works on the mesh scaled to 0…1000 along its largest extent.
  hacd.SetConcavity(1000.0 * concavity_um / (hi - lo).maxCoeff());
  hacd.SetAddExtraDistPoints(true);
  hacd.SetAddNeighboursDistPoints(true);
  hacd.SetAddFacesPoints(true);
  hacd.Compute();
  const long* partition = hacd.GetPartition();
  std::map<long, std::vector<int>> members;  // cluster → node indices, each once
  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    auto& m = members[partition[t]];
    for (int i = 0; i < 3; ++i) m.push_back(triangles(i, t));
  }
  std::vector<std::vector<Vec3>> out;
  for (auto& [cluster, m] : members) {
    std::sort(m.begin(), m.end());
    m.erase(std::unique(m.begin(), m.end()), m.end());
    std::vector<Vec3> p;
    for (int i : m) p.push_back(nodes[static_cast<std::size_t>(i)]);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

BodyShape make_body_shape(const CellGeometry& cell, const Eigen::Isometry3d& to_body,
                          double margin_um, double tolerance_um) {
  // Boundary nodes in the body frame, and the triangles renumbered onto them.
  std::vector<Vec3> nodes;
  std::vector<int> index(static_cast<std::size_t>(cell.mesh.node_count()), -1);
  for (int n : cell.surface.nodes) {
    index[static_cast<std::size_t>(n)] = static_cast<int>(nodes.size());
    nodes.push_back(to_body * Vec3(cell.mesh.rest_positions.col(n)));
  }
  Mat3Xi triangles(3, cell.surface.triangles.cols());
  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    for (int i = 0; i < 3; ++i) {
      triangles(i, t) = index[static_cast<std::size_t>(cell.surface.triangles(i, t))];
    }
  }
  BodyShape out;
  const Hull whole = hull_of(nodes);
  out.hull_concavity_um = whole.deepest_um;
  if (whole.deepest_um <= tolerance_um) {
    out.kind = "convex hull";
    out.shape = shape_of(whole, margin_um);
    out.hull_vertices = static_cast<int>(whole.vertices.size());
    out.concavity_um = whole.deepest_um;
    return out;
  }
  out.kind = "compound";
  auto compound = std::make_unique<btCompoundShape>();
  for (const std::vector<Vec3>& patch : patches(nodes, triangles, tolerance_um)) {
    if (patch.size() < 4) continue;  // a sliver patch: its neighbours' hulls cover it
    const Hull h = hull_of(patch);
    out.pieces.push_back(shape_of(h, margin_um));
    compound->addChildShape(btTransform::getIdentity(), out.pieces.back().get());
    out.hull_vertices += static_cast<int>(h.vertices.size());
    out.concavity_um = std::max(out.concavity_um, h.deepest_um);
  }
  out.shape = std::move(compound);
  return out;
}

}  // namespace filosim::rigid
