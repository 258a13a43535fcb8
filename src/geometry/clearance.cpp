#include "geometry/clearance.h"

#include <algorithm>

#include "geometry/closest_points.h"

namespace filosim {

SurfaceIndex::SurfaceIndex(const Mat3X& positions, const Surface& surface) {
  std::vector<Box3> boxes;
  for (Eigen::Index t = 0; t < surface.triangles.cols(); ++t) {
    Box3 box;
    for (int i = 0; i < 3; ++i) {
      corners_.push_back(positions.col(surface.triangles(i, t)));
      box.extend(corners_.back());
    }
    boxes.push_back(box);
  }
  tree_ = AabbTree(boxes);
}

namespace {

Box3 grown(Box3 box, double margin) {
  box.min().array() -= margin;
  box.max().array() += margin;
  return box;
}

}  // namespace

double surface_gap(const SurfaceIndex& a, const SurfaceIndex& b, double limit) {
  // Growing one side's boxes by the limit keeps every pair closer than the limit.
  double gap = kNoGap;
  b.tree().query(grown(a.tree().bounds(), limit), [&](int tb) {
    a.tree().query(grown(bounding_box({b.vertex(tb, 0), b.vertex(tb, 1), b.vertex(tb, 2)}), limit),
                   [&](int ta) {
                     const auto c = closest_triangle_triangle(a.vertex(ta, 0), a.vertex(ta, 1),
                                                              a.vertex(ta, 2), b.vertex(tb, 0),
                                                              b.vertex(tb, 1), b.vertex(tb, 2));
                     gap = std::min(gap, c.distance);
                   });
  });
  return gap < limit ? gap : kNoGap;
}

double chain_surface_gap(const Mat3X& nodes, double radius, Eigen::Index first_segment,
                         const SurfaceIndex& surface, double limit) {
  double gap = kNoGap;
  for (Eigen::Index s = first_segment; s + 1 < nodes.cols(); ++s) {
    const Vec3 p0 = nodes.col(s), p1 = nodes.col(s + 1);
    surface.tree().query(bounding_box({p0, p1}, radius + limit), [&](int t) {
      const auto c = closest_segment_triangle(p0, p1, surface.vertex(t, 0), surface.vertex(t, 1),
                                              surface.vertex(t, 2));
      gap = std::min(gap, c.distance - radius);
    });
  }
  return gap < limit ? gap : kNoGap;
}

double chain_chain_gap(const Mat3X& a, double radius_a, const Mat3X& b, double radius_b,
                       double limit) {
  const double reach = radius_a + radius_b + limit;
  const Box3 all_a(Vec3(a.rowwise().minCoeff()), Vec3(a.rowwise().maxCoeff()));
  const Box3 all_b(Vec3(b.rowwise().minCoeff()), Vec3(b.rowwise().maxCoeff()));
  if (!grown(all_a, reach).intersects(all_b)) return kNoGap;
  double gap = kNoGap;
  for (Eigen::Index i = 0; i + 1 < a.cols(); ++i) {
    const Box3 box_a = bounding_box({a.col(i), a.col(i + 1)}, reach);
    for (Eigen::Index j = 0; j + 1 < b.cols(); ++j) {
      if (!box_a.intersects(bounding_box({b.col(j), b.col(j + 1)}))) continue;
      const auto c = closest_segment_segment(a.col(i), a.col(i + 1), b.col(j), b.col(j + 1));
      gap = std::min(gap, c.distance - radius_a - radius_b);
    }
  }
  return gap < limit ? gap : kNoGap;
}

double chain_self_gap(const Mat3X& nodes, double radius, double separation, double limit) {
  double gap = kNoGap;
  std::vector<double> arc(static_cast<std::size_t>(nodes.cols()), 0.0);
  for (Eigen::Index i = 1; i < nodes.cols(); ++i) {
    arc[static_cast<std::size_t>(i)] =
        arc[static_cast<std::size_t>(i - 1)] + (nodes.col(i) - nodes.col(i - 1)).norm();
  }
  for (Eigen::Index i = 0; i + 1 < nodes.cols(); ++i) {
    for (Eigen::Index j = i + 2; j + 1 < nodes.cols(); ++j) {
      if (arc[static_cast<std::size_t>(j)] - arc[static_cast<std::size_t>(i + 1)] < separation)
        continue;
      const auto c =
          closest_segment_segment(nodes.col(i), nodes.col(i + 1), nodes.col(j), nodes.col(j + 1));
      gap = std::min(gap, c.distance - 2.0 * radius);
    }
  }
  return gap < limit ? gap : kNoGap;
}

}  // namespace filosim
