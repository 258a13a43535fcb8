#include "tet_test_meshes.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

namespace filosim::test {

namespace {

double signed_volume(const TetMesh& mesh, Eigen::Index e) {
  Mat3 d;
  for (int a = 0; a < 3; ++a) {
    d.col(a) =
        mesh.rest_positions.col(mesh.tets(a + 1, e)) - mesh.rest_positions.col(mesh.tets(0, e));
  }
  return d.determinant() / 6.0;
}

void orient_positively(TetMesh& mesh) {
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    if (signed_volume(mesh, e) < 0.0) std::swap(mesh.tets(2, e), mesh.tets(3, e));
  }
}

bool all_positive(const TetMesh& mesh) {
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    if (!(signed_volume(mesh, e) > 0.0)) return false;
  }
  return true;
}

}  // namespace

TetMesh box_mesh(int nx, int ny, int nz, const Vec3& size_um) {
  const auto node = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  TetMesh mesh;
  mesh.rest_positions.resize(3, (nx + 1) * (ny + 1) * (nz + 1));
  for (int k = 0; k <= nz; ++k) {
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        mesh.rest_positions.col(node(i, j, k)) =
            Vec3(size_um.x() * i / nx, size_um.y() * j / ny, size_um.z() * k / nz);
      }
    }
  }
  // Kuhn: the six monotone paths from corner 000 to 111 through the cube's edges; every cell
  // uses the same main diagonal, so neighbouring cells share faces exactly.
  static constexpr std::array<std::array<int, 3>, 6> kPermutations = {
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  mesh.tets.resize(4, 6 * nx * ny * nz);
  Eigen::Index e = 0;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        for (const auto& perm : kPermutations) {
          std::array<int, 3> c = {i, j, k};
          mesh.tets(0, e) = node(c[0], c[1], c[2]);
          for (int step = 0; step < 3; ++step) {
            ++c[static_cast<size_t>(perm[static_cast<size_t>(step)])];
            mesh.tets(step + 1, e) = node(c[0], c[1], c[2]);
          }
          ++e;
        }
      }
    }
  }
  orient_positively(mesh);
  return mesh;
}

TetMesh ball_mesh(int n, double radius_um, const Vec3& center_um) {
  return ellipsoid_mesh(n, Vec3::Constant(radius_um), center_um);
}

TetMesh ellipsoid_mesh(int n, const Vec3& radii_um, const Vec3& center_um) {
  TetMesh mesh = box_mesh(2 * n, 2 * n, 2 * n, Vec3::Constant(2.0));
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
    const Vec3 p = mesh.rest_positions.col(i) - Vec3::Ones();
    const double shell = p.cwiseAbs().maxCoeff();
    Vec3 on_ball = Vec3::Zero();
    if (shell > 0.0) {
      // Each cube shell onto its sphere by the area-balancing map of the cube's surface
      // (x ↦ x √(1 − y²/2 − z²/2 + y²z²/3), cyclically), which keeps cells of even size.
      const Vec3 q = p / shell, q2 = q.cwiseProduct(q);
      on_ball = shell * Vec3(q.x() * std::sqrt(1 - q2.y() / 2 - q2.z() / 2 + q2.y() * q2.z() / 3),
                             q.y() * std::sqrt(1 - q2.z() / 2 - q2.x() / 2 + q2.z() * q2.x() / 3),
                             q.z() * std::sqrt(1 - q2.x() / 2 - q2.y() / 2 + q2.x() * q2.y() / 3));
    }
    mesh.rest_positions.col(i) = center_um + radii_um.cwiseProduct(on_ball);
  }
  orient_positively(mesh);
  if (!all_positive(mesh)) throw std::logic_error("ellipsoid_mesh: degenerate tetrahedron");
  return mesh;
}

std::vector<Eigen::Index> boundary_nodes(const TetMesh& mesh) {
  std::map<std::array<int, 3>, int> face_count;
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> face{};
      int f = 0;
      for (int a = 0; a < 4; ++a) {
        if (a != skip) face[static_cast<size_t>(f++)] = mesh.tets(a, e);
      }
      std::sort(face.begin(), face.end());
      ++face_count[face];
    }
  }
  std::vector<Eigen::Index> nodes;
  for (const auto& [face, count] : face_count) {
    if (count == 1) nodes.insert(nodes.end(), face.begin(), face.end());
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

void jitter_interior(TetMesh& mesh, double spacing_um, double fraction, RandomStream& random) {
  const std::vector<Eigen::Index> boundary = boundary_nodes(mesh);
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
    if (std::binary_search(boundary.begin(), boundary.end(), i)) continue;
    for (int d = 0; d < 3; ++d)
      mesh.rest_positions(d, i) += fraction * spacing_um * random.uniform(-1, 1);
  }
  if (!all_positive(mesh)) throw std::logic_error("jitter_interior: inverted a tetrahedron");
}

double mesh_volume(const TetMesh& mesh) {
  double v = 0.0;
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) v += signed_volume(mesh, e);
  return v;
}

}  // namespace filosim::test
