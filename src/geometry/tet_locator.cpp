#include "geometry/tet_locator.h"

namespace filosim {

Vec4 barycentric_coordinates(const Mat3X& positions, const Mat4Xi& tets, Eigen::Index tet,
                             const Vec3& p) {
  const Vec3 x0 = positions.col(tets(0, tet));
  Mat3 m;
  for (int i = 0; i < 3; ++i) m.col(i) = positions.col(tets(i + 1, tet)) - x0;
  const Vec3 b = m.fullPivLu().solve(p - x0);
  return Vec4(1.0 - b.sum(), b.x(), b.y(), b.z());
}

Vec3 embedded_position(const Mat3X& positions, const Mat4Xi& tets, const TetEmbedding& e) {
  Vec3 p = Vec3::Zero();
  for (int i = 0; i < 4; ++i) p += e.barycentric[i] * positions.col(tets(i, e.tet));
  return p;
}

TetLocator::TetLocator(const TetMesh& mesh) : mesh_(mesh) {
  std::vector<Box3> boxes(static_cast<std::size_t>(mesh.tet_count()));
  for (Eigen::Index e = 0; e < mesh.tet_count(); ++e) {
    Box3& b = boxes[static_cast<std::size_t>(e)];
    for (int i = 0; i < 4; ++i) b.extend(Vec3(mesh.rest_positions.col(mesh.tets(i, e))));
  }
  tree_ = AabbTree(boxes);
}

std::optional<TetEmbedding> TetLocator::locate(const Vec3& p, double tolerance) const {
  std::optional<TetEmbedding> best;
  double best_depth = -tolerance;
  tree_.query(Box3(p, p), [&](int e) {
    const Vec4 b = barycentric_coordinates(mesh_.rest_positions, mesh_.tets, e, p);
    const double depth = b.minCoeff();
    if (depth > best_depth || (depth == best_depth && best && e < best->tet)) {
      best_depth = depth;
      best = TetEmbedding{e, b};
    }
  });
  return best;
}

}  // namespace filosim
