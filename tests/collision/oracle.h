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

/// The gap between two triangles along the unit direction n (contact.h, two body surfaces):
/// min n·(y − x) over x ∈ a, y ∈ b with y − x parallel to n, by clipping the two triangles'
/// projections onto the plane normal to n against each other (Sutherland–Hodgman) and taking
/// the smallest height difference at the overlap's corners, where the affine difference is
/// least. `found` is false when the projections do not overlap.
struct AlongDirection {
  bool found = false;
  double gap = 0.0;
};
AlongDirection gap_along(const Triangle& a, const Triangle& b, const Vec3& n);

}  // namespace filosim::oracle
