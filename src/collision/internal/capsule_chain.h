#pragma once
// A filopodium as the proximity layer sees it: its segments as capsules of its radius, with the
// two filters of its self pairs (docs/architecture.md, "Collision").
#include <vector>

#include "collision/internal/pair_geometry.h"
#include "collision/internal/primitive_tree.h"
#include "collision/internal/surface_component.h"

namespace filosim {

class CapsuleChain {
 public:
  /// positions: 3×(k+1) node positions [µm], k >= 1, taken as the rest shape for the filters;
  /// radius_um > 0; alarm_um > 0.
  CapsuleChain(double radius_um, const Eigen::Ref<const Mat3X>& positions, double alarm_um);

  double radius_um() const { return radius_um_; }
  int primitive_count() const { return static_cast<int>(positions_.cols()) - 1; }
  Capsule capsule(int s) const { return {{positions_.col(s), positions_.col(s + 1)}, radius_um_}; }
  btDbvtVolume volume(int s, double expand) const {
    return expanded_box(capsule(s).axis, radius_um_ + expand);
  }
  void set_positions(const Eigen::Ref<const Mat3X>& positions) { positions_ = positions; }
  const Mat3X& positions() const { return positions_; }

  /// Segments s0 < s1 closer along the chain than a capsule reaches: the arc length between them
  /// at rest is below 2r + alarm. A straight chain then has no self pair at all (its segments'
  /// surfaces are exactly that arc length minus 2r apart), and a chain bent back onto itself
  /// has them. "Adjacent segments" of docs/scene-format.md are the special case s1 = s0 + 1.
  bool neighbours(int s0, int s1) const;

  /// The root filter against the chain's own body: its first segment against the triangles it
  /// touches at rest (within its radius plus the alarm distance of the segment's axis) and the
  /// faces of the root tetrahedron. Set once, from the body at the chain's rest positions.
  /// body_tree: the body's tree over its triangles.
  void set_root(int body_component, const SurfaceComponent& body, const PrimitiveTree& body_tree,
                int root_tet);
  int root_body() const { return root_body_; }
  bool root_filtered(int segment, int triangle) const;

 private:
  double radius_um_;
  double alarm_um_;
  Mat3X positions_;
  std::vector<double> rest_arc_um_;  ///< arc length from the root to each node, at rest
  int root_body_ = -1;
  std::vector<int> root_triangles_;  ///< sorted
};

}  // namespace filosim
