#pragma once
// Surface-to-surface gaps between bodies and filopodia at rest, for the collision-free start:
// a body is its boundary triangles, a filopodium a chain of capsules (swept spheres of its
// radius about the centreline segments). A gap is a surface-to-surface distance, negative for
// interpenetration (docs/architecture.md, Contacts), computed with the exact closest points.
#include <limits>

#include "common/types.h"
#include "geometry/aabb_tree.h"
#include "geometry/surface.h"

namespace filosim {

constexpr double kNoGap = std::numeric_limits<double>::infinity();

/// A body's boundary triangles in a bounding-volume tree.
class SurfaceIndex {
 public:
  /// Copies what it needs from `positions` (3×n) and `surface`.
  SurfaceIndex(const Mat3X& positions, const Surface& surface);
  const AabbTree& tree() const { return tree_; }
  Vec3 vertex(int triangle, int corner) const { return corners_[3 * triangle + corner]; }

 private:
  std::vector<Vec3> corners_;
  AabbTree tree_;
};

/// The smallest distance between the two surfaces where it is below `limit`, else kNoGap (0
/// where they intersect; containment of one body in the other is not a gap: see the caller).
double surface_gap(const SurfaceIndex& a, const SurfaceIndex& b, double limit);

/// The smallest gap between the capsules of segments [first_segment, k) of the chain `nodes`
/// (3×(k+1), radius r) and the surface, where it is below `limit`, else kNoGap.
double chain_surface_gap(const Mat3X& nodes, double radius, Eigen::Index first_segment,
                         const SurfaceIndex& surface, double limit);

/// The smallest gap between the capsules of two chains, where below `limit`, else kNoGap.
double chain_chain_gap(const Mat3X& a, double radius_a, const Mat3X& b, double radius_b,
                       double limit);

/// The smallest gap between capsules of one chain that are at least `separation` apart along
/// it (arc length between their nearest ends); closer pairs overlap by construction wherever
/// the segments are shorter than the diameter. Below `limit`, else kNoGap.
double chain_self_gap(const Mat3X& nodes, double radius, double separation, double limit);

}  // namespace filosim
