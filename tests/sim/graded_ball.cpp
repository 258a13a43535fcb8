#include "graded_ball.h"

#include "common/error.h"
#include "geometry/tet_mesh_measures.h"

namespace filosim::test {

void regrade_ball(CellGeometry& cell, const Vec3& centre, double radius, const Vec3& pole,
                  double alpha) {
  const Vec3 a = -alpha * pole.normalized();
  Mat3X& x = cell.mesh.rest_positions;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const Vec3 y = (x.col(i) - centre) / radius;
    const double denominator = 1.0 - 2.0 * a.dot(y) + a.squaredNorm() * y.squaredNorm();
    const Vec3 mapped =
        ((1.0 - a.squaredNorm()) * (y - a) - (y - a).squaredNorm() * a) / denominator;
    x.col(i) = centre + radius * mapped;
  }
  for (Eigen::Index t = 0; t < cell.mesh.tet_count(); ++t) {
    if (!(signed_tet_volume(cell.mesh, t) > 0)) {
      throw NumericalError("regrade_ball: tetrahedron " + std::to_string(t) + " turned over");
    }
  }
  x.colwise() += centre - mesh_centroid(cell.mesh);
  cell.rest_centroid_um = mesh_centroid(cell.mesh);
  cell.rest_volume_um3 = mesh_volume(cell.mesh);
}

double surface_edge_length_near(const CellGeometry& cell, const Vec3& p, double distance) {
  const Mat3X& x = cell.mesh.rest_positions;
  const Mat3Xi& tri = cell.surface.triangles;
  double sum = 0.0;
  int edges = 0;
  for (Eigen::Index t = 0; t < tri.cols(); ++t) {
    const Vec3 c = (x.col(tri(0, t)) + x.col(tri(1, t)) + x.col(tri(2, t))) / 3.0;
    if ((c - p).norm() > distance) continue;
    for (int k = 0; k < 3; ++k) {
      sum += (x.col(tri(k, t)) - x.col(tri((k + 1) % 3, t))).norm();
      ++edges;
    }
  }
  return edges > 0 ? sum / edges : 0.0;
}

}  // namespace filosim::test
