#include "clearance_oracle.h"

#include <algorithm>

#include "geometry/closest_points.h"

namespace filosim::test {
namespace {

Vec3 corner(const CellGeometry& c, Eigen::Index t, int i) {
  return c.mesh.rest_positions.col(c.surface.triangles(i, t));
}

}  // namespace

SceneGaps brute_force_gaps(const Geometry& g) {
  SceneGaps gaps;
  for (std::size_t a = 0; a < g.cells.size(); ++a) {
    for (std::size_t b = a + 1; b < g.cells.size(); ++b) {
      const CellGeometry &ca = g.cells[a], &cb = g.cells[b];
      for (Eigen::Index ta = 0; ta < ca.surface.triangles.cols(); ++ta) {
        for (Eigen::Index tb = 0; tb < cb.surface.triangles.cols(); ++tb) {
          gaps.body_body = std::min(
              gaps.body_body,
              closest_triangle_triangle(corner(ca, ta, 0), corner(ca, ta, 1), corner(ca, ta, 2),
                                        corner(cb, tb, 0), corner(cb, tb, 1), corner(cb, tb, 2))
                  .distance);
        }
      }
    }
  }
  for (const FilopodiumGeometry& f : g.filopodia) {
    for (const CellGeometry& c : g.cells) {
      const bool own = c.label == f.cell;
      for (Eigen::Index s = own ? 1 : 0; s + 1 < f.node_count(); ++s) {
        for (Eigen::Index t = 0; t < c.surface.triangles.cols(); ++t) {
          const double d =
              closest_segment_triangle(f.rest_positions.col(s), f.rest_positions.col(s + 1),
                                       corner(c, t, 0), corner(c, t, 1), corner(c, t, 2))
                  .distance -
              f.radius_um;
          double& gap = own ? gaps.filopodium_own_body : gaps.filopodium_other_body;
          gap = std::min(gap, d);
        }
      }
    }
  }
  for (std::size_t i = 0; i < g.filopodia.size(); ++i) {
    for (std::size_t j = i + 1; j < g.filopodia.size(); ++j) {
      const FilopodiumGeometry &a = g.filopodia[i], &b = g.filopodia[j];
      for (Eigen::Index s = 0; s + 1 < a.node_count(); ++s) {
        for (Eigen::Index t = 0; t + 1 < b.node_count(); ++t) {
          const double d =
              closest_segment_segment(a.rest_positions.col(s), a.rest_positions.col(s + 1),
                                      b.rest_positions.col(t), b.rest_positions.col(t + 1))
                  .distance -
              a.radius_um - b.radius_um;
          gaps.filopodium_filopodium = std::min(gaps.filopodium_filopodium, d);
        }
      }
    }
  }
  return gaps;
}

}  // namespace filosim::test
