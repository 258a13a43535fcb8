#include "mesh_checks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "geometry/tet_mesh_measures.h"

namespace filosim::test {

::testing::AssertionResult surface_is_closed_and_outward(const TetMesh& mesh, const Surface& s) {
  double tet_volume = 0.0;
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    const double v = signed_tet_volume(mesh, e);
    if (!(v > 0))
      return ::testing::AssertionFailure() << "tetrahedron " << e << " has volume " << v;
    tet_volume += v;
  }
  std::map<std::pair<int, int>, int> directed;
  double flux = 0.0;
  const auto& x = mesh.rest_positions;
  for (Eigen::Index t = 0; t < s.triangles.cols(); ++t) {
    int shared = 0;
    for (int i = 0; i < 3; ++i) {
      ++directed[{s.triangles(i, t), s.triangles((i + 1) % 3, t)}];
      for (int k = 0; k < 4; ++k)
        shared += mesh.tets(k, s.triangle_tet[static_cast<std::size_t>(t)]) == s.triangles(i, t);
    }
    if (shared != 3)
      return ::testing::AssertionFailure() << "triangle " << t << " is not a face of its tet";
    const Vec3 a = x.col(s.triangles(0, t)), b = x.col(s.triangles(1, t)),
               c = x.col(s.triangles(2, t));
    flux += a.dot((b - a).cross(c - a)) / 6.0;
  }
  for (const auto& [edge, n] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    if (n != 1 || back == directed.end() || back->second != 1) {
      return ::testing::AssertionFailure()
             << "edge " << edge.first << "-" << edge.second << " is not shared by two triangles";
    }
  }
  if (std::abs(flux - tet_volume) > 1e-9 * tet_volume) {
    return ::testing::AssertionFailure()
           << "surface flux volume " << flux << " != tet volume " << tet_volume;
  }
  return ::testing::AssertionSuccess();
}

double min_surface_angle_deg(const TetMesh& mesh, const Surface& s) {
  double smallest = 180.0;
  for (Eigen::Index t = 0; t < s.triangles.cols(); ++t) {
    for (int i = 0; i < 3; ++i) {
      const Vec3 a = mesh.rest_positions.col(s.triangles(i, t));
      const Vec3 u = mesh.rest_positions.col(s.triangles((i + 1) % 3, t)) - a;
      const Vec3 v = mesh.rest_positions.col(s.triangles((i + 2) % 3, t)) - a;
      smallest =
          std::min(smallest, std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / std::numbers::pi);
    }
  }
  return smallest;
}

}  // namespace filosim::test
