#include "collision/internal/capsule_chain.h"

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

void CapsuleChain::set_root(int body_component, const SurfaceComponent& body,
                            const PrimitiveTree& body_tree, int root_tet) {
  root_body_ = body_component;
  root_triangles_.clear();
  for (int t = 0; t < static_cast<int>(body.triangle_tet.size()); ++t) {
    if (root_tet >= 0 && body.triangle_tet[t] == root_tet) root_triangles_.push_back(t);
  }
  // The triangles the root segment touches at rest: those whose (grown) boxes meet its box grown
  // by its reach, then the exact distance.
  struct Near : btDbvt::ICollide {
    std::vector<int> leaves;
    void Process(const btDbvtNode* leaf) override {
      leaves.push_back(PrimitiveTree::primitive(leaf));
    }
  } near;
  const Capsule first = capsule(0);
  const double reach = radius_um_ + alarm_um_;
  if (!body_tree.empty()) {
    body_tree.dbvt().collideTV(body_tree.root(), expanded_box(first.axis, reach), near);
  }
  for (const int t : near.leaves) {
    const TriangleVertices v = body.triangle(t);
    if (closest_segment_triangle(first.axis[0], first.axis[1], v[0], v[1], v[2]).distance < reach) {
      root_triangles_.push_back(t);
    }
  }
  std::sort(root_triangles_.begin(), root_triangles_.end());
  root_triangles_.erase(std::unique(root_triangles_.begin(), root_triangles_.end()),
                        root_triangles_.end());
}

bool CapsuleChain::root_filtered(int segment, int triangle) const {
  return segment == 0 &&
         std::binary_search(root_triangles_.begin(), root_triangles_.end(), triangle);
}

}  // namespace filosim
