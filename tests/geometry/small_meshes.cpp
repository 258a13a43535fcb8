#include "small_meshes.h"

#include <algorithm>
#include <array>

#include "geometry/tet_mesh_measures.h"

namespace filosim::test {

TetMesh kuhn_block(int n, double h, const Vec3& origin) {
  const int m = n + 1;
  const auto id = [m](int i, int j, int k) { return i + m * (j + m * k); };
  TetMesh mesh;
  mesh.rest_positions.resize(3, m * m * m);
  for (int k = 0; k < m; ++k) {
    for (int j = 0; j < m; ++j) {
      for (int i = 0; i < m; ++i) mesh.rest_positions.col(id(i, j, k)) = origin + h * Vec3(i, j, k);
    }
  }
  std::vector<Eigen::Vector4i> tets;
  std::array<int, 3> axes = {0, 1, 2};
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        std::sort(axes.begin(), axes.end());
        do {
          std::array<int, 3> c = {i, j, k};
          Eigen::Vector4i t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[static_cast<std::size_t>(axes[static_cast<std::size_t>(s)])];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          tets.push_back(t);
        } while (std::next_permutation(axes.begin(), axes.end()));
      }
    }
  }
  mesh.tets.resize(4, static_cast<Eigen::Index>(tets.size()));
  for (std::size_t e = 0; e < tets.size(); ++e) {
    mesh.tets.col(static_cast<Eigen::Index>(e)) = tets[e];
    if (signed_tet_volume(mesh, static_cast<Eigen::Index>(e)) < 0) {
      std::swap(mesh.tets(2, static_cast<Eigen::Index>(e)),
                mesh.tets(3, static_cast<Eigen::Index>(e)));
    }
  }
  return mesh;
}

TetMesh kuhn_cube(double s, const Vec3& origin) { return kuhn_block(1, s, origin); }

Mat3X chain(std::initializer_list<Vec3> points) {
  Mat3X m(3, static_cast<Eigen::Index>(points.size()));
  Eigen::Index i = 0;
  for (const Vec3& p : points) m.col(i++) = p;
  return m;
}

}  // namespace filosim::test
