#include "render/segment_voxels.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace filosim::segment_voxels_internal {

Walk plan_walk(const VoxelGridGeometry& grid, const Vec3& a, const Vec3& b) {
  Walk w;
  if (!a.allFinite() || !b.allFinite() || (grid.size.array() <= 0).any()) return w;
  // In index coordinates voxel i spans [i, i + 1) and the grid [0, size).
  const Vec3 u = (a - grid.origin_um).cwiseQuotient(grid.voxel_size_um);
  const Vec3 v = (b - grid.origin_um).cwiseQuotient(grid.voxel_size_um);
  const Vec3 d = v - u;
  // Clip the parameter range [0, 1] to the grid box (Liang–Barsky): far-away ends never reach
  // an integer conversion, and the walk's length is bounded by the grid.
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double n = grid.size[k];
    if (d[k] == 0.0) {
      if (!(u[k] >= 0.0 && u[k] <= n)) return w;
      continue;
    }
    double lo = (0.0 - u[k]) / d[k], hi = (n - u[k]) / d[k];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
  }
  if (!(t0 <= t1)) return w;
  // The ends themselves where unclipped (not u + 1 · d, which may round differently), so that
  // consecutive segments of a polyline meet in the same voxel.
  const auto voxel = [&](double t, int k) {
    const double x = std::floor(t == 0.0 ? u[k] : t == 1.0 ? v[k] : u[k] + t * d[k]);
    return static_cast<int>(std::clamp(x, 0.0, static_cast<double>(grid.size[k] - 1)));
  };
  constexpr double kNever = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    w.first[k] = voxel(t0, k);
    w.last[k] = voxel(t1, k);
    if (w.first[k] == w.last[k]) {
      w.next_t[k] = w.step_t[k] = kNever;
      continue;
    }
    // The first face crossed along axis k: the upper face of the first voxel when moving up,
    // its lower face when moving down.
    const double face = d[k] > 0.0 ? w.first[k] + 1.0 : w.first[k];
    w.next_t[k] = (face - u[k]) / d[k];
    w.step_t[k] = 1.0 / std::abs(d[k]);
  }
  w.empty = false;
  return w;
}

}  // namespace filosim::segment_voxels_internal
