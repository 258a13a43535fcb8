#include "collision/capsule_chain.h"

#include <algorithm>
#include <cassert>

#include "geometry/closest_points.h"

namespace filosim {

CapsuleChain::CapsuleChain(double radius_um, const Eigen::Ref<const Mat3X>& positions,
                           double alarm_um)
    : radius_um_(radius_um), alarm_um_(alarm_um), positions_(positions) {
  assert(positions.cols() >= 2);
  rest_arc_um_.assign(static_cast<std::size_t>(positions.cols()), 0.0);
  for (Eigen::Index i = 1; i < positions.cols(); ++i) {
    rest_arc_um_[i] = rest_arc_um_[i - 1] + (positions.col(i) - positions.col(i - 1)).norm();
  }
}

bool CapsuleChain::neighbours(int s0, int s1) const {
  if (s0 > s1) std::swap(s0, s1);
  // Arc length strictly between the segments: from the end of s0 to the start of s1.
  const double between = rest_arc_um_[s1] - rest_arc_um_[s0 + 1];
  // The tolerance settles ties (segments exactly at the reach) towards "neighbours", so rounding
  // in the arc lengths cannot turn a straight chain's farthest-reaching pair into a contact.
  return between < (2.0 * radius_um_ + alarm_um_) * (1.0 + 1e-9);
}

void CapsuleChain::set_root(int body_component, const SurfaceComponent& body, int root_tet) {
  root_body_ = body_component;
  root_triangles_.clear();
  const Capsule first = capsule(0);
  const double reach = radius_um_ + alarm_um_;
  const Vec3 lo = first.axis[0].cwiseMin(first.axis[1]).array() - reach;
  const Vec3 hi = first.axis[0].cwiseMax(first.axis[1]).array() + reach;
  for (int t = 0; t < body.primitive_count(); ++t) {
    const bool of_root_tet = root_tet >= 0 && t < static_cast<int>(body.triangle_tet.size()) &&
                             body.triangle_tet[t] == root_tet;
    const TriangleVertices v = body.triangle(t);
    const Vec3 tlo = v[0].cwiseMin(v[1]).cwiseMin(v[2]), thi = v[0].cwiseMax(v[1]).cwiseMax(v[2]);
    const bool near =
        (tlo.array() <= hi.array()).all() && (thi.array() >= lo.array()).all() &&
        closest_segment_triangle(first.axis[0], first.axis[1], v[0], v[1], v[2]).distance < reach;
    if (of_root_tet || near) root_triangles_.push_back(t);
  }
}

bool CapsuleChain::root_filtered(int segment, int triangle) const {
  return segment == 0 &&
         std::binary_search(root_triangles_.begin(), root_triangles_.end(), triangle);
}

}  // namespace filosim
