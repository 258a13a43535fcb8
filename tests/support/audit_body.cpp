#include "support/audit_body.h"

#include <algorithm>
#include <array>

#include "support/audit_geometry.h"

namespace filosim::test {

namespace {

template <int N>
Box box_of(const std::array<Vec3, N>& points) {
  Box b;
  for (const Vec3& p : points) b.extend(p);
  return b;
}

Box point_box(const Vec3& p) { return Box{p, p}; }

}  // namespace

IndexedBody::IndexedBody(const AuditBody& body)
    : body_(&body), triangles_(boundary_triangles(body.tets)) {
  std::vector<Box> triangle_boxes, tet_boxes;
  std::vector<bool> on_surface(static_cast<std::size_t>(body.nodes.cols()), false);
  for (Eigen::Index t = 0; t < triangles_.cols(); ++t) {
    triangle_boxes.push_back(triangle_box(static_cast<int>(t)));
    for (int k = 0; k < 3; ++k) on_surface[static_cast<std::size_t>(triangles_(k, t))] = true;
  }
  for (Eigen::Index e = 0; e < body.tets.cols(); ++e) {
    Box b;
    for (int k = 0; k < 4; ++k) b.extend(Vec3(body.nodes.col(body.tets(k, e))));
    tet_boxes.push_back(b);
  }
  for (std::size_t i = 0; i < on_surface.size(); ++i) {
    if (on_surface[i]) surface_nodes_.push_back(static_cast<int>(i));
  }
  triangle_tree_ = BoxTree(triangle_boxes);
  tet_tree_ = BoxTree(tet_boxes);
}

Box IndexedBody::triangle_box(int t) const {
  return box_of<3>({node(triangles_(0, t)), node(triangles_(1, t)), node(triangles_(2, t))});
}

bool IndexedBody::contains(const Vec3& p) const {
  bool inside = false;
  tet_tree_.overlapping(point_box(p), [&](int e) {
    const auto& t = body_->tets;
    if (!inside &&
        point_in_tetrahedron(p, node(t(0, e)), node(t(1, e)), node(t(2, e)), node(t(3, e))))
      inside = true;
  });
  return inside;
}

double IndexedBody::surface_distance(const Vec3& p, double cutoff) const {
  double best = cutoff;
  const Box q = point_box(p);
  triangle_tree_.nearest([&](const Box& b) { return b.distance(q); },
                         [&](int t) {
                           best = std::min(best, point_triangle_distance(p, node(triangles_(0, t)),
                                                                         node(triangles_(1, t)),
                                                                         node(triangles_(2, t))));
                         },
                         best);
  return best;
}

double IndexedBody::signed_distance(const Vec3& p) const {
  const double d = surface_distance(p, std::numeric_limits<double>::infinity());
  return contains(p) ? -d : d;
}

double IndexedBody::triangle_distance(const Vec3& a0, const Vec3& a1, const Vec3& a2,
                                      double cutoff) const {
  double best = cutoff;
  const Box q = box_of<3>({a0, a1, a2});
  triangle_tree_.nearest(
      [&](const Box& b) { return b.distance(q); },
      [&](int t) {
        best = std::min(best,
                        triangle_triangle_distance(a0, a1, a2, node(triangles_(0, t)),
                                                   node(triangles_(1, t)), node(triangles_(2, t))));
      },
      best);
  return best;
}

double IndexedBody::segment_distance(const Vec3& a0, const Vec3& a1, double cutoff) const {
  double best = cutoff;
  const Box q = box_of<2>({a0, a1});
  triangle_tree_.nearest(
      [&](const Box& b) { return b.distance(q); },
      [&](int t) {
        best = std::min(
            best, segment_triangle_distance(a0, a1, node(triangles_(0, t)), node(triangles_(1, t)),
                                            node(triangles_(2, t))));
      },
      best);
  return best;
}

void IndexedBody::minimise_over_triangle(const Vec3& a0, const Vec3& a1, const Vec3& a2,
                                         double tolerance, double& best) const {
  const Vec3 c = (a0 + a1 + a2) / 3.0;
  const double radius = std::max({(a0 - c).norm(), (a1 - c).norm(), (a2 - c).norm()});
  const double here = signed_distance(c);
  best = std::min(best, here);
  if (here - radius >= best - tolerance || radius < tolerance) return;
  const Vec3 m01 = 0.5 * (a0 + a1), m12 = 0.5 * (a1 + a2), m20 = 0.5 * (a2 + a0);
  for (const Vec3& v : {m01, m12, m20}) best = std::min(best, signed_distance(v));
  minimise_over_triangle(a0, m01, m20, tolerance, best);
  minimise_over_triangle(m01, a1, m12, tolerance, best);
  minimise_over_triangle(m20, m12, a2, tolerance, best);
  minimise_over_triangle(m01, m12, m20, tolerance, best);
}

void IndexedBody::minimise_over_segment(const Vec3& a0, const Vec3& a1, double tolerance,
                                        double& best) const {
  const Vec3 c = 0.5 * (a0 + a1);
  const double radius = 0.5 * (a1 - a0).norm();
  const double here = signed_distance(c);
  best = std::min(best, here);
  if (here - radius >= best - tolerance || radius < tolerance) return;
  minimise_over_segment(a0, c, tolerance, best);
  minimise_over_segment(c, a1, tolerance, best);
}

}  // namespace filosim::test
