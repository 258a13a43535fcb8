#include "geometry/mesh_quality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace filosim {

std::array<double, 6> dihedral_angles(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // Outward face normals n_i opposite vertex i; the interior angle at the edge shared by faces
  // i and j is π minus the angle between their outward normals.
  const std::array<Vec3, 4> x = {a, b, c, d};
  std::array<Vec3, 4> n;
  for (int i = 0; i < 4; ++i) {
    const Vec3& p = x[(i + 1) % 4];
    const Vec3& q = x[(i + 2) % 4];
    const Vec3& r = x[(i + 3) % 4];
    Vec3 m = (q - p).cross(r - p).normalized();
    if (m.dot(x[i] - p) > 0) m = -m;
    n[i] = m;
  }
  // Edge (k, l) is shared by the faces opposite the other two vertices.
  constexpr int edges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  std::array<double, 6> angles;
  for (int e = 0; e < 6; ++e) {
    int faces[2], f = 0;
    for (int i = 0; i < 4; ++i) {
      if (i != edges[e][0] && i != edges[e][1]) faces[f++] = i;
    }
    const double cosine = std::clamp(n[faces[0]].dot(n[faces[1]]), -1.0, 1.0);
    angles[e] = std::numbers::pi - std::acos(cosine);
  }
  return angles;
}

double radius_edge_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // Circumcentre o = a + M⁻¹ r with rows of M the edges from a and r_i = |e_i|²/2.
  Mat3 m;
  m.row(0) = (b - a).transpose();
  m.row(1) = (c - a).transpose();
  m.row(2) = (d - a).transpose();
  const double det = m.determinant();
  if (det == 0.0) return std::numeric_limits<double>::infinity();
  const Vec3 r(m.row(0).squaredNorm() / 2, m.row(1).squaredNorm() / 2, m.row(2).squaredNorm() / 2);
  const double circumradius = (m.inverse() * r).norm();
  const double shortest =
      std::sqrt(std::min({(b - a).squaredNorm(), (c - a).squaredNorm(), (d - a).squaredNorm(),
                          (c - b).squaredNorm(), (d - b).squaredNorm(), (d - c).squaredNorm()}));
  return circumradius / shortest;
}

MeshQuality mesh_quality(const TetMesh& mesh) {
  MeshQuality q;
  q.min_dihedral_deg = std::numeric_limits<double>::infinity();
  q.max_dihedral_deg = 0.0;
  q.max_radius_edge_ratio = 0.0;
  const auto& x = mesh.rest_positions;
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    const Vec3 a = x.col(mesh.tets(0, e)), b = x.col(mesh.tets(1, e)), c = x.col(mesh.tets(2, e)),
               d = x.col(mesh.tets(3, e));
    for (const double angle : dihedral_angles(a, b, c, d)) {
      q.min_dihedral_deg = std::min(q.min_dihedral_deg, angle * 180.0 / std::numbers::pi);
      q.max_dihedral_deg = std::max(q.max_dihedral_deg, angle * 180.0 / std::numbers::pi);
    }
    q.max_radius_edge_ratio = std::max(q.max_radius_edge_ratio, radius_edge_ratio(a, b, c, d));
  }
  if (mesh.tet_count() == 0) q.min_dihedral_deg = 0.0;
  return q;
}

double mean_edge_length(const TetMesh& mesh) {
  constexpr int edges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  double sum = 0.0;
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    for (const auto& edge : edges) {
      sum += (mesh.rest_positions.col(mesh.tets(edge[0], e)) -
              mesh.rest_positions.col(mesh.tets(edge[1], e)))
                 .norm();
    }
  }
  return mesh.tet_count() > 0 ? sum / (6.0 * static_cast<double>(mesh.tet_count())) : 0.0;
}

}  // namespace filosim
