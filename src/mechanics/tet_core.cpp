#include "mechanics/tet_core.h"

#include <Eigen/LU>
#include <algorithm>
#include <limits>

namespace filosim {

namespace {

Mat3 edge_matrix(const TetMesh& mesh, Eigen::Index e) {
  const Vec3 x0 = mesh.rest_positions.col(mesh.tets(0, e));
  Mat3 d;
  for (int a = 0; a < 3; ++a) d.col(a) = mesh.rest_positions.col(mesh.tets(a + 1, e)) - x0;
  return d;
}

// The tetrahedron whose smallest barycentric coordinate of p is largest: the one containing p
// (all coordinates >= 0) or, outside the mesh, the nearest in that sense.
Eigen::Index containing_tet(const TetMesh& mesh, const Vec3& p) {
  Eigen::Index best = 0;
  double best_min = -std::numeric_limits<double>::infinity();
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    const Vec3 b =
        edge_matrix(mesh, e).partialPivLu().solve(p - mesh.rest_positions.col(mesh.tets(0, e)));
    const double smallest = std::min(1.0 - b.sum(), b.minCoeff());
    if (smallest > best_min) {
      best_min = smallest;
      best = e;
    }
  }
  return best;
}

}  // namespace

Vec3 tet_mesh_centroid(const TetMesh& mesh) {
  Vec3 weighted = Vec3::Zero();
  double volume = 0.0;
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    const double v = edge_matrix(mesh, e).determinant() / 6.0;
    Vec3 center = Vec3::Zero();
    for (int a = 0; a < 4; ++a) center += 0.25 * mesh.rest_positions.col(mesh.tets(a, e));
    weighted += v * center;
    volume += v;
  }
  return weighted / volume;
}

std::vector<Eigen::Index> select_core_nodes(const TetMesh& mesh, double core_radius_um) {
  const Vec3 centroid = tet_mesh_centroid(mesh);
  std::vector<Eigen::Index> core;
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
    if ((mesh.rest_positions.col(i) - centroid).norm() <= core_radius_um) core.push_back(i);
  }
  if (mesh.tet_count() > 0) {
    const Eigen::Index e = containing_tet(mesh, centroid);
    for (int a = 0; a < 4; ++a) core.push_back(mesh.tets(a, e));
  }
  std::sort(core.begin(), core.end());
  core.erase(std::unique(core.begin(), core.end()), core.end());
  return core;
}

}  // namespace filosim
