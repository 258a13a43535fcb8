#include "render_fixtures.h"

#include <array>
#include <cmath>
#include <stdexcept>

namespace filosim::test {
namespace {

double signed_volume(const Mat3X& x, const Eigen::Vector4i& t) {
  return (x.col(t[1]) - x.col(t[0]))
             .cross(x.col(t[2]) - x.col(t[0]))
             .dot(x.col(t[3]) - x.col(t[0])) /
         6.0;
}

// Kuhn's 6 tetrahedra of the unit cube share its diagonal from corner 0 to corner 7; corner
// bits are x = 1, y = 2, z = 4. One per order in which the axes are crossed.
constexpr std::array<std::array<int, 3>, 6> kAxisOrders = {
    {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};

TetMesh grid_mesh(const Vec3& lo, const Vec3& hi, const Vec3i& cells) {
  TetMesh m;
  const Vec3i nodes = cells + Vec3i::Ones();
  m.rest_positions.resize(3, nodes.prod());
  const auto id = [&](int i, int j, int k) { return (k * nodes.y() + j) * nodes.x() + i; };
  for (int k = 0; k < nodes.z(); ++k)
    for (int j = 0; j < nodes.y(); ++j)
      for (int i = 0; i < nodes.x(); ++i) {
        const Vec3 u(i, j, k);
        m.rest_positions.col(id(i, j, k)) =
            lo + (hi - lo).cwiseProduct(u.cwiseQuotient(cells.cast<double>()));
      }
  m.tets.resize(4, 6 * cells.prod());
  int t = 0;
  for (int k = 0; k < cells.z(); ++k)
    for (int j = 0; j < cells.y(); ++j)
      for (int i = 0; i < cells.x(); ++i)
        for (const auto& order : kAxisOrders) {
          int corner = 0;
          Eigen::Vector4i tet;
          tet[0] = id(i, j, k);
          for (int s = 0; s < 3; ++s) {
            corner |= 1 << order[s];
            tet[s + 1] = id(i + (corner & 1), j + ((corner >> 1) & 1), k + ((corner >> 2) & 1));
          }
          if (signed_volume(m.rest_positions, tet) < 0) std::swap(tet[2], tet[3]);
          m.tets.col(t++) = tet;
        }
  return m;
}

}  // namespace

TetMesh box_mesh(const Vec3& lo, const Vec3& hi, const Vec3i& cells) {
  return grid_mesh(lo, hi, cells);
}

TetMesh ellipsoid_mesh(const Vec3& centre, const Vec3& semi_axes_um, int n) {
  TetMesh m = grid_mesh(Vec3::Constant(-1), Vec3::Constant(1), Vec3i::Constant(n));
  for (Eigen::Index i = 0; i < m.node_count(); ++i) {
    const Vec3 u = m.rest_positions.col(i);
    const double r2 = u.norm();
    const Vec3 ball = r2 > 0 ? Vec3(u * (u.cwiseAbs().maxCoeff() / r2)) : Vec3::Zero();
    m.rest_positions.col(i) = centre + ball.cwiseProduct(semi_axes_um);
  }
  for (Eigen::Index t = 0; t < m.tet_count(); ++t) {
    if (!(signed_volume(m.rest_positions, m.tets.col(t)) > 0)) {
      throw std::logic_error("ellipsoid_mesh: inverted tetrahedron");
    }
  }
  return m;
}

CellGeometry make_cell(int label, TetMesh mesh) {
  CellGeometry c;
  c.label = label;
  c.mesh = std::move(mesh);
  Vec3 moment = Vec3::Zero();
  for (Eigen::Index t = 0; t < c.mesh.tet_count(); ++t) {
    const double v = signed_volume(c.mesh.rest_positions, c.mesh.tets.col(t));
    Vec3 centroid = Vec3::Zero();
    for (int i = 0; i < 4; ++i) centroid += 0.25 * c.mesh.rest_positions.col(c.mesh.tets(i, t));
    c.rest_volume_um3 += v;
    moment += v * centroid;
  }
  c.rest_centroid_um = moment / c.rest_volume_um3;
  return c;
}

FilopodiumGeometry make_filopodium(int label, int cell, int index_in_cell, const Mat3X& nodes,
                                   double radius_um) {
  FilopodiumGeometry f;
  f.label = label;
  f.cell = cell;
  f.index_in_cell = index_in_cell;
  f.radius_um = radius_um;
  f.rest_positions = nodes;
  const Eigen::Index n = nodes.cols();
  std::vector<Vec3> tangent(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3 back = i > 0 ? Vec3((nodes.col(i) - nodes.col(i - 1)).normalized()) : Vec3::Zero();
    const Vec3 ahead =
        i + 1 < n ? Vec3((nodes.col(i + 1) - nodes.col(i)).normalized()) : Vec3::Zero();
    tangent[i] = (back + ahead).normalized();
  }
  f.rest_rotations.push_back(Quat::FromTwoVectors(Vec3::UnitX(), tangent[0]));
  for (Eigen::Index i = 1; i < n; ++i) {
    f.rest_rotations.push_back(
        (Quat::FromTwoVectors(tangent[i - 1], tangent[i]) * f.rest_rotations.back()).normalized());
  }
  return f;
}

Mat3X straight_nodes(const Vec3& a, const Vec3& b, int elements) {
  Mat3X x(3, elements + 1);
  for (int i = 0; i <= elements; ++i) x.col(i) = a + (b - a) * (double(i) / elements);
  return x;
}

Frame rigidly_moved_frame(const Geometry& g, const Mat3& rotation, const Vec3& translation) {
  Frame f = rest_frame(g);
  const Quat q(rotation);
  for (Mat3X& x : f.body_positions) x = (rotation * x).colwise() + translation;
  for (Mat3X& x : f.filopodium_positions) x = (rotation * x).colwise() + translation;
  for (auto& rotations : f.filopodium_rotations)
    for (Quat& r : rotations) r = q * r;
  return f;
}

}  // namespace filosim::test
