#pragma once
// The voxels a straight segment passes through, as a 6-connected walk (docs/outputs.md, ground
// truth): the centreline rule of the filopodium masks, which keeps a filopodium thinner than
// the voxel spacing in its mask.
#include "common/types.h"
#include "render/phantom_grid.h"

namespace filosim {

/// Calls visit(i, j, k) for each voxel of `grid` on the walk from a to b: it starts in the
/// voxel that holds a (voxels are half-open, [lo, hi) on every axis), ends in the one that
/// holds b, and each step crosses one face into the neighbour the segment enters next. Where
/// the segment leaves a voxel through an edge or a corner exactly, the walk crosses the faces
/// one at a time in axis order x, y, z, so it also visits a voxel that the segment only
/// touches. The parts of the segment outside the grid are skipped; a segment with a
/// non-finite end visits nothing. Every voxel is visited once per segment.
template <class Visit>
void for_each_voxel_on_segment(const VoxelGridGeometry& grid, const Vec3& a, const Vec3& b,
                               Visit&& visit);

namespace segment_voxels_internal {

/// The walk in index space: the clipped segment's first and last voxels and the parameters of
/// its face crossings. Empty when the segment misses the grid.
struct Walk {
  bool empty = true;
  Vec3i first, last;  ///< voxel indices, inside the grid
  Vec3 next_t;        ///< parameter of the next crossing per axis
  Vec3 step_t;        ///< parameter between crossings per axis
};

Walk plan_walk(const VoxelGridGeometry& grid, const Vec3& a, const Vec3& b);

}  // namespace segment_voxels_internal

template <class Visit>
void for_each_voxel_on_segment(const VoxelGridGeometry& grid, const Vec3& a, const Vec3& b,
                               Visit&& visit) {
  segment_voxels_internal::Walk w = segment_voxels_internal::plan_walk(grid, a, b);
  if (w.empty) return;
  Vec3i v = w.first;
  visit(v.x(), v.y(), v.z());
  // The step counts are integers, so the walk ends in `last` however the crossing parameters
  // round; rounding can only swap the order of two nearly simultaneous crossings.
  while (v != w.last) {
    int axis = -1;
    for (int d = 0; d < 3; ++d) {
      if (v[d] == w.last[d]) continue;
      if (axis < 0 || w.next_t[d] < w.next_t[axis]) axis = d;
    }
    v[axis] += w.last[axis] > v[axis] ? 1 : -1;
    w.next_t[axis] += w.step_t[axis];
    visit(v.x(), v.y(), v.z());
  }
}

}  // namespace filosim
