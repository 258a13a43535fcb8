#include "render/label_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/closest_points.h"
#include "geometry/tet_locator.h"
#include "render/segment_voxels.h"

namespace filosim {
namespace {

// Who set a voxel of the cell mask: a body, or a filopodium (then its index).
constexpr int kBody = -1;

struct VoxelRange {
  Vec3i lo, hi;  // inclusive; empty when lo > hi somewhere
};

// The voxels whose centres lie in [min, max].
VoxelRange centres_within(const VoxelGridGeometry& g, const Vec3& min, const Vec3& max) {
  VoxelRange r;
  for (int a = 0; a < 3; ++a) {
    const double lo = (min[a] - g.origin_um[a]) / g.voxel_size_um[a] - 0.5;
    const double hi = (max[a] - g.origin_um[a]) / g.voxel_size_um[a] - 0.5;
    r.lo[a] = std::max(0, static_cast<int>(std::ceil(lo)));
    r.hi[a] = std::min(g.size[a] - 1, static_cast<int>(std::floor(hi)));
  }
  return r;
}

Vec3 centre(const VoxelGridGeometry& g, int i, int j, int k) {
  return g.origin_um + (Vec3(i, j, k).array() + 0.5).matrix().cwiseProduct(g.voxel_size_um);
}

template <class F>
void for_each_voxel(const VoxelRange& r, F&& f) {
  for (int k = r.lo.z(); k <= r.hi.z(); ++k)
    for (int j = r.lo.y(); j <= r.hi.y(); ++j)
      for (int i = r.lo.x(); i <= r.hi.x(); ++i) f(i, j, k);
}

// Whether barycentric coordinates (weights of a tetrahedron's last three vertices) lie in it,
// within barycentric_tolerance as TetLocator counts them: by signs alone a voxel centre on a face
// two tetrahedra share could fall out of both (built with FMA, a mesh of a sphere whose nodes
// share the voxel grid's planes lost 1.9 % of its voxels so).
bool in_tetrahedron(const Vec3& b) {
  return b.minCoeff() >= -barycentric_tolerance && b.sum() <= 1.0 + barycentric_tolerance;
}

// Whether p lies in a cell's current body (in any of its tetrahedra).
bool body_holds(const CellGeometry& cell, const Mat3X& x, const Vec3& p) {
  const Mat4Xi& tets = cell.mesh.tets;
  for (Eigen::Index t = 0; t < tets.cols(); ++t) {
    const Vec3 x0 = x.col(tets(0, t));
    Mat3 ds;
    for (int a = 0; a < 3; ++a) ds.col(a) = x.col(tets(a + 1, t)) - x0;
    const Vec3 lo = x0.cwiseMin((ds.colwise() + x0).rowwise().minCoeff());
    const Vec3 hi = x0.cwiseMax((ds.colwise() + x0).rowwise().maxCoeff());
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) continue;
    if (!(std::abs(ds.determinant()) > 0.0)) continue;
    if (in_tetrahedron(ds.inverse() * (p - x0))) return true;
  }
  return false;
}

// Depth of p inside a cell's body: its distance to the body's current surface.
double body_depth(const CellGeometry& cell, const Mat3X& x, const Vec3& p) {
  double d = std::numeric_limits<double>::infinity();
  const Mat3Xi& t = cell.surface.triangles;
  for (Eigen::Index f = 0; f < t.cols(); ++f) {
    d = std::min(
        d, closest_point_triangle(p, x.col(t(0, f)), x.col(t(1, f)), x.col(t(2, f))).distance);
  }
  return d;
}

// Depth of p inside a filopodium's tube: radius minus the distance to its centreline.
double tube_depth(const FilopodiumGeometry& f, const Mat3X& x, const Vec3& p) {
  double d = std::numeric_limits<double>::infinity();
  for (Eigen::Index s = 0; s + 1 < x.cols(); ++s) {
    d = std::min(d, closest_segment_segment(p, p, x.col(s), x.col(s + 1)).distance);
  }
  return f.radius_um - d;
}

class Rasterizer {
 public:
  Rasterizer(const Geometry& g, const Frame& frame, const VoxelGridGeometry& grid)
      : g_(g), frame_(frame), grid_(grid) {
    const auto n = static_cast<std::size_t>(grid.voxel_count());
    masks_.cells = VolumeU16(grid.size, grid.voxel_size_um, grid.origin_um);
    masks_.filopodia = VolumeU16(grid.size, grid.voxel_size_um, grid.origin_um);
    setter_.assign(n, kBody);
    body_of_.assign(n, 0);
  }

  LabelMasks run() {
    for (std::size_t c = 0; c < g_.cells.size(); ++c) rasterize_body(c);
    for (std::size_t f = 0; f < g_.filopodia.size(); ++f) rasterize_filopodium(f);
    // A filopodium voxel belongs to its cell.
    for (std::size_t v = 0; v < masks_.filopodia.size(); ++v) {
      const int fil = masks_.filopodia[v];
      if (fil != 0 && masks_.cells[v] != cell_of_filopodium(fil)) masks_.filopodia[v] = 0;
    }
    return std::move(masks_);
  }

 private:
  int cell_of_filopodium(int label) const {
    return g_.filopodia[static_cast<std::size_t>(label - 1)].cell;
  }
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(grid_.linear_index(i, j, k));
  }

  // Depth of a voxel centre in whatever set the cell mask there.
  double owner_depth(std::size_t v, const Vec3& p) const {
    const int setter = setter_[v];
    if (setter == kBody) {
      const int cell = masks_.cells[v];
      return body_depth(g_.cells[static_cast<std::size_t>(cell - 1)],
                        frame_.body_positions[static_cast<std::size_t>(cell - 1)], p);
    }
    return tube_depth(g_.filopodia[static_cast<std::size_t>(setter)],
                      frame_.filopodium_positions[static_cast<std::size_t>(setter)], p);
  }

  // Claims voxel v for `cell` (set by a body, or by filopodium `setter`) at depth `depth`
  // (computed lazily: only ties need it).
  template <class Depth>
  bool claim(std::size_t v, const Vec3& p, int cell, int setter, const Depth& depth) {
    const int owner = masks_.cells[v];
    if (owner == cell) return true;
    if (owner != 0) {
      ++masks_.tie_voxels;
      if (depth() <= owner_depth(v, p)) return false;
    }
    masks_.cells[v] = static_cast<std::uint16_t>(cell);
    setter_[v] = setter;
    return true;
  }

  void rasterize_body(std::size_t c) {
    const CellGeometry& cell = g_.cells[c];
    const Mat3X& x = frame_.body_positions[c];
    const int label = cell.label;
    for (Eigen::Index t = 0; t < cell.mesh.tets.cols(); ++t) {
      const Vec3 x0 = x.col(cell.mesh.tets(0, t));
      Mat3 ds;
      for (int a = 0; a < 3; ++a) ds.col(a) = x.col(cell.mesh.tets(a + 1, t)) - x0;
      const double det = ds.determinant();
      if (!(std::abs(det) > 0.0)) continue;  // a flat element holds no voxel centre
      const Mat3 inverse = ds.inverse();
      Vec3 lo = x0, hi = x0;
      for (int a = 0; a < 3; ++a) {
        lo = lo.cwiseMin(x.col(cell.mesh.tets(a + 1, t)));
        hi = hi.cwiseMax(x.col(cell.mesh.tets(a + 1, t)));
      }
      for_each_voxel(centres_within(grid_, lo, hi), [&](int i, int j, int k) {
        const Vec3 p = centre(grid_, i, j, k);
        if (!in_tetrahedron(inverse * (p - x0))) return;
        const std::size_t v = index(i, j, k);
        body_of_[v] = static_cast<std::uint16_t>(label);
        claim(v, p, label, kBody, [&] { return body_depth(cell, x, p); });
      });
    }
  }

  // Two passes per segment (docs/outputs.md, ground truth): the voxels whose centres lie in
  // the capsule, then the voxels of the centreline's walk that the first pass missed (a
  // filopodium thinner than the voxel spacing can pass between voxel centres); then the tip's.
  void rasterize_filopodium(std::size_t f) {
    const FilopodiumGeometry& fil = g_.filopodia[f];
    const Mat3X& x = frame_.filopodium_positions[f];
    const double r = fil.radius_um;
    if (x.cols() == 0) return;
    for (Eigen::Index s = 0; s + 1 < x.cols(); ++s) {
      const Vec3 a = x.col(s), b = x.col(s + 1);
      const VoxelRange range = centres_within(grid_, a.cwiseMin(b) - Vec3::Constant(r),
                                              a.cwiseMax(b) + Vec3::Constant(r));
      for_each_voxel(range, [&](int i, int j, int k) {
        const Vec3 p = centre(grid_, i, j, k);
        if (closest_segment_segment(p, p, a, b).distance <= r) mark_filopodium(f, i, j, k);
      });
      for_each_voxel_on_segment(grid_, a, b, [&](int i, int j, int k) {
        const Vec3 p = centre(grid_, i, j, k);
        if (closest_segment_segment(p, p, a, b).distance > r) mark_filopodium(f, i, j, k);
      });
    }
    // The tip's voxel is the filopodium's wherever the tip lies outside its body, even where
    // the body holds the voxel's centre: a filopodium that reaches out of its body by less
    // than the voxel spacing is still in the filopodium mask.
    const Vec3 tip = x.col(x.cols() - 1);
    const std::int64_t v = grid_.voxel_of(tip.x(), tip.y(), tip.z());
    const auto c = static_cast<std::size_t>(fil.cell - 1);
    if (v < 0 || body_holds(g_.cells[c], frame_.body_positions[c], tip)) return;
    const std::int64_t nx = grid_.size.x(), ny = grid_.size.y();
    mark_filopodium(f, static_cast<int>(v % nx), static_cast<int>(v / nx % ny),
                    static_cast<int>(v / (nx * ny)), true);
  }

  // Voxel (i, j, k) is filopodium f's: its cell claims it in the cell mask (its depth, the
  // radius minus the centre's distance to the centreline, is negative for a voxel taken for
  // its centreline alone, so any body or tube that holds the centre wins the tie), and unless
  // the centre lies in the cell's own body (the tip's voxel excepted), the filopodium claims it
  // in the filopodium mask.
  void mark_filopodium(std::size_t f, int i, int j, int k, bool tip = false) {
    const FilopodiumGeometry& fil = g_.filopodia[f];
    const Mat3X& x = frame_.filopodium_positions[f];
    const Vec3 p = centre(grid_, i, j, k);
    const std::size_t v = index(i, j, k);
    const auto depth = [&] { return tube_depth(fil, x, p); };
    if (!claim(v, p, fil.cell, static_cast<int>(f), depth)) return;
    if (!tip && body_of_[v] == fil.cell) return;  // inside its own body: not filopodium
    const int other = masks_.filopodia[v];
    if (other == fil.label) return;
    if (other != 0) {
      ++masks_.tie_voxels;
      const std::size_t o = static_cast<std::size_t>(other - 1);
      if (depth() <= tube_depth(g_.filopodia[o], frame_.filopodium_positions[o], p)) return;
    }
    masks_.filopodia[v] = static_cast<std::uint16_t>(fil.label);
  }

  const Geometry& g_;
  const Frame& frame_;
  const VoxelGridGeometry& grid_;
  LabelMasks masks_;
  std::vector<int> setter_;             // per voxel: kBody or the filopodium index
  std::vector<std::uint16_t> body_of_;  // per voxel: the cell whose body holds its centre
};

}  // namespace

LabelMasks rasterize_labels(const Geometry& geometry, const Frame& frame,
                            const VoxelGridGeometry& grid) {
  return Rasterizer(geometry, frame, grid).run();
}

}  // namespace filosim
