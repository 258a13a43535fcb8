#pragma once
// Exact closest points between segments, points and triangles (closed forms after Ericson,
// "Real-Time Collision Detection", 2005, §5.1). Shared by the collision-free start of the
// geometry and by the collision narrowphase; tested against brute force in tests/geometry.
#include "common/types.h"

namespace filosim {

/// Closest points p = a0 + s (a1 − a0) and q = b0 + t (b1 − b0), s, t in [0, 1].
struct SegmentSegmentClosest {
  double s = 0.0;
  double t = 0.0;
  Vec3 p = Vec3::Zero();
  Vec3 q = Vec3::Zero();
  double distance = 0.0;
};

/// Handles degenerate (zero-length) and parallel segments; for parallel overlapping segments
/// one of the equally close pairs is returned.
SegmentSegmentClosest closest_segment_segment(const Vec3& a0, const Vec3& a1, const Vec3& b0,
                                              const Vec3& b1);

/// The point of triangle (t0, t1, t2) closest to p, with its barycentric coordinates.
struct PointTriangleClosest {
  Vec3 barycentric = Vec3::Zero();  ///< weights of t0, t1, t2; sum 1, each >= 0
  Vec3 point = Vec3::Zero();
  double distance = 0.0;
};

PointTriangleClosest closest_point_triangle(const Vec3& p, const Vec3& t0, const Vec3& t1,
                                            const Vec3& t2);

/// Closest points between segment (a0, a1) and triangle (t0, t1, t2); distance 0 where they
/// intersect (then p == q is the intersection point).
struct SegmentTriangleClosest {
  double s = 0.0;                   ///< p = a0 + s (a1 − a0)
  Vec3 barycentric = Vec3::Zero();  ///< q = Σ barycentric_i t_i
  Vec3 p = Vec3::Zero();
  Vec3 q = Vec3::Zero();
  double distance = 0.0;
};

SegmentTriangleClosest closest_segment_triangle(const Vec3& a0, const Vec3& a1, const Vec3& t0,
                                                const Vec3& t1, const Vec3& t2);

/// Closest points between two triangles; distance 0 where they intersect.
struct TriangleTriangleClosest {
  Vec3 barycentric_a = Vec3::Zero();
  Vec3 barycentric_b = Vec3::Zero();
  Vec3 p = Vec3::Zero();  ///< on triangle a
  Vec3 q = Vec3::Zero();  ///< on triangle b
  double distance = 0.0;
};

TriangleTriangleClosest closest_triangle_triangle(const Vec3& a0, const Vec3& a1, const Vec3& a2,
                                                  const Vec3& b0, const Vec3& b1, const Vec3& b2);

}  // namespace filosim
