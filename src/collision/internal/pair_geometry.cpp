#include "collision/internal/pair_geometry.h"

namespace filosim {

Vec3 outward_normal(const TriangleVertices& t) {
  const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

bool directly_behind(const Vec3& x, const Vec3& closest, const Vec3& outward,
                     double lateral_tolerance) {
  const Vec3 d = x - closest;
  const double h = outward.dot(d);
  if (!(h < 0.0)) return false;
  return (d - h * outward).norm() <= lateral_tolerance * d.norm();
}

}  // namespace filosim
