#pragma once
// A brute-force distance oracle, independent of the code under test (no geometry/closest_points,
// no Bullet): exact point–segment, point–triangle, segment–segment, segment–triangle and
// triangle–triangle distances, each the minimum over all feature pairs that can hold it.
#include <array>

#include "common/types.h"

namespace filosim::oracle {

struct Closest {
  double distance = 0.0;
  Vec3 p = Vec3::Zero();  ///< on the first primitive
  Vec3 q = Vec3::Zero();  ///< on the second
};

using Triangle = std::array<Vec3, 3>;

Closest point_segment(const Vec3& p, const Vec3& a, const Vec3& b);
Closest point_triangle(const Vec3& p, const Triangle& t);
Closest segment_segment(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1);
Closest segment_triangle(const Vec3& a0, const Vec3& a1, const Triangle& t);
Closest triangle_triangle(const Triangle& a, const Triangle& b);

}  // namespace filosim::oracle
