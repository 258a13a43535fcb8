#pragma once
// One body of an audited frame, indexed for distance queries: its boundary triangles and its
// tetrahedra in bounding-box trees, the signed distance of a point to it, and the minimum of
// that signed distance over a triangle or a segment (the interpenetration audit's queries).
#include <vector>

#include "support/box_tree.h"
#include "support/interpenetration_audit.h"

namespace filosim::test {

class IndexedBody {
 public:
  explicit IndexedBody(const AuditBody& body);

  const AuditBody& body() const { return *body_; }
  const Mat3Xi& triangles() const { return triangles_; }
  const std::vector<int>& surface_nodes() const { return surface_nodes_; }
  const Box& bounds() const { return triangle_tree_.bounds(); }
  Box triangle_box(int t) const;
  Vec3 node(Eigen::Index i) const { return body_->nodes.col(i); }

  /// Whether p lies in one of the tetrahedra.
  bool contains(const Vec3& p) const;
  /// Distance from p to the boundary, or `cutoff` when it is not below it.
  double surface_distance(const Vec3& p, double cutoff) const;
  /// Negative inside (minus the distance to the boundary), positive outside.
  double signed_distance(const Vec3& p) const;

  /// Smallest distance from the triangle (a0, a1, a2) to the boundary, or `cutoff`; 0 when
  /// the triangle crosses it.
  double triangle_distance(const Vec3& a0, const Vec3& a1, const Vec3& a2, double cutoff) const;
  /// The same for the segment (a0, a1).
  double segment_distance(const Vec3& a0, const Vec3& a1, double cutoff) const;

  /// The minimum of signed_distance over the triangle or the segment, lowered into `best` and
  /// searched only where it can be below best − tolerance (branch and bound, see
  /// interpenetration_audit.h).
  void minimise_over_triangle(const Vec3& a0, const Vec3& a1, const Vec3& a2, double tolerance,
                              double& best) const;
  void minimise_over_segment(const Vec3& a0, const Vec3& a1, double tolerance, double& best) const;

 private:
  const AuditBody* body_;
  Mat3Xi triangles_;
  std::vector<int> surface_nodes_;
  BoxTree triangle_tree_, tet_tree_;
};

}  // namespace filosim::test
