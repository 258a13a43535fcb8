#include "geometry/tet_mesh_measures.h"

#include <algorithm>
#include <array>
#include <vector>

namespace filosim {

double signed_tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

double signed_tet_volume(const TetMesh& mesh, Eigen::Index tet) {
  const auto& x = mesh.rest_positions;
  const auto& t = mesh.tets;
  return signed_tet_volume(x.col(t(0, tet)), x.col(t(1, tet)), x.col(t(2, tet)), x.col(t(3, tet)));
}

double mesh_volume(const TetMesh& mesh) {
  double v = 0.0;
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) v += signed_tet_volume(mesh, e);
  return v;
}

Vec3 mesh_centroid(const TetMesh& mesh) {
  Vec3 moment = Vec3::Zero();
  double volume = 0.0;
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    const double v = signed_tet_volume(mesh, e);
    Vec3 centre = Vec3::Zero();
    for (int i = 0; i < 4; ++i) centre += mesh.rest_positions.col(mesh.tets(i, e));
    moment += v * centre / 4.0;
    volume += v;
  }
  return moment / volume;
}

namespace {

// The one even permutation of t (so the orientation is kept) that starts with its smallest
// index followed by the smallest of the other three: of the 12 orientation-preserving
// orderings of a tetrahedron, a canonical one.
std::array<int, 4> canonical_rotation(const std::array<int, 4>& t) {
  const int k = static_cast<int>(std::min_element(t.begin(), t.end()) - t.begin());
  // Double transpositions bring position k to the front.
  std::array<int, 4> r;
  switch (k) {
    case 0: r = t; break;
    case 1: r = {t[1], t[0], t[3], t[2]}; break;
    case 2: r = {t[2], t[3], t[0], t[1]}; break;
    default: r = {t[3], t[2], t[1], t[0]}; break;
  }
  // A cyclic rotation of the last three is even too.
  const int j = static_cast<int>(std::min_element(r.begin() + 1, r.end()) - r.begin());
  if (j == 2) return {r[0], r[2], r[3], r[1]};
  if (j == 3) return {r[0], r[3], r[1], r[2]};
  return r;
}

}  // namespace

TetMesh canonical_tet_mesh(const Mat3X& positions, const Mat4Xi& tets) {
  const Eigen::Index n = positions.cols();
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  for (Eigen::Index e = 0; e < tets.cols(); ++e) {
    for (int i = 0; i < 4; ++i) used[static_cast<std::size_t>(tets(i, e))] = 1;
  }
  std::vector<int> order;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (used[static_cast<std::size_t>(i)]) order.push_back(static_cast<int>(i));
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const Vec3 pa = positions.col(a), pb = positions.col(b);
    return std::lexicographical_compare(pa.data(), pa.data() + 3, pb.data(), pb.data() + 3) ||
           (pa == pb && a < b);
  });
  std::vector<int> new_index(static_cast<std::size_t>(n), -1);
  TetMesh out;
  out.rest_positions.resize(3, static_cast<Eigen::Index>(order.size()));
  for (std::size_t k = 0; k < order.size(); ++k) {
    new_index[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
    out.rest_positions.col(static_cast<Eigen::Index>(k)) = positions.col(order[k]);
  }
  std::vector<std::array<int, 4>> cells(static_cast<std::size_t>(tets.cols()));
  for (Eigen::Index e = 0; e < tets.cols(); ++e) {
    std::array<int, 4> t;
    for (int i = 0; i < 4; ++i) t[i] = new_index[static_cast<std::size_t>(tets(i, e))];
    cells[static_cast<std::size_t>(e)] = canonical_rotation(t);
  }
  std::sort(cells.begin(), cells.end());
  out.tets.resize(4, tets.cols());
  for (std::size_t e = 0; e < cells.size(); ++e) {
    for (int i = 0; i < 4; ++i) out.tets(i, static_cast<Eigen::Index>(e)) = cells[e][i];
  }
  return out;
}

}  // namespace filosim
