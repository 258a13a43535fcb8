#pragma once
// How deep two flat primitives (triangles or segments) overlap along a given direction: the
// penetration depth of intersecting triangles, and of a capsule axis crossing a triangle where
// EPA's minimal direction would push it into the body.
#include <span>

#include "common/types.h"

namespace filosim {

struct DirectionalDepth {
  bool found = false;  ///< false: no line along n meets both primitives
  /// max n·(x − y) over x ∈ A, y ∈ B with x − y parallel to n: how far B must move along n
  /// until A and B only touch (≥ 0 when they intersect).
  double depth = 0.0;
  Vec3 weights_a = Vec3::Zero();  ///< x = Σ weights_a[i] a[i]
  Vec3 weights_b = Vec3::Zero();  ///< y = Σ weights_b[j] b[j]
  Vec3 point_a = Vec3::Zero();    ///< x
  Vec3 point_b = Vec3::Zero();    ///< y
};

/// A and B have 2 (segment) or 3 (triangle) vertices; n is a unit vector. Exact: the maximum of
/// the height difference over the overlap of the two projections along n is attained at a
/// vertex of one inside the other's projection or where two projected edges cross.
DirectionalDepth directional_depth(std::span<const Vec3> a, std::span<const Vec3> b, const Vec3& n);

}  // namespace filosim
