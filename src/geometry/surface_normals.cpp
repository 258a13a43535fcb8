#include "geometry/surface_normals.h"

namespace filosim {

namespace {
Vec3 doubled_area_vector(const Mat3X& x, const Surface& s, Eigen::Index t) {
  const Vec3 a = x.col(s.triangles(0, t)), b = x.col(s.triangles(1, t)),
             c = x.col(s.triangles(2, t));
  return (b - a).cross(c - a);
}
}  // namespace

Vec3 triangle_normal(const Mat3X& positions, const Surface& surface, Eigen::Index t) {
  return doubled_area_vector(positions, surface, t).normalized();
}

Mat3X vertex_normals(const Mat3X& positions, const Surface& surface) {
  Mat3X n = Mat3X::Zero(3, positions.cols());
  for (Eigen::Index t = 0; t < surface.triangles.cols(); ++t) {
    const Vec3 w = doubled_area_vector(positions, surface, t);
    for (int i = 0; i < 3; ++i) n.col(surface.triangles(i, t)) += w;
  }
  for (const int v : surface.nodes) n.col(v).normalize();
  return n;
}

Vec3 interpolated_normal(const Mat3X& vertex_normals, const Surface& surface, Eigen::Index t,
                         const Vec3& barycentric) {
  Vec3 n = Vec3::Zero();
  for (int i = 0; i < 3; ++i) n += barycentric[i] * vertex_normals.col(surface.triangles(i, t));
  return n.normalized();
}

}  // namespace filosim
