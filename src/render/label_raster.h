#pragma once
// Ground-truth masks of a frame on the output grid (docs/outputs.md, ground truth): a voxel belongs
// to the component that contains its centre, and to a filopodium whose centreline passes
// through it.
//
// Cell mask: the cell whose body (any tetrahedron of its current mesh) or filopodia (capsules of
// the filopodium's radius around its segments) contain the voxel's centre, or one of whose
// filopodia's segments passes through the voxel (the 6-connected walk of
// render/segment_voxels.h). The walk keeps a filopodium thinner than the voxel spacing in the
// masks: it can pass between voxel centres, and the centre test alone then finds nothing.
// Where two cells claim a voxel (contacts resolved to within the discretisation), the one
// whose surface is farther from the centre keeps it and the voxel is counted as a tie; a voxel
// taken for a centreline alone has a negative depth, so it yields to any body or tube that
// holds its centre.
// Filopodium mask: the filopodium whose voxel it is (as above) while its own body does not hold
// the centre; the same depth rule between filopodia; a filopodium voxel whose cell lost the
// voxel is cleared.
#include <cstdint>
#include <vector>

#include "geometry/cell_geometry.h"
#include "geometry/frame.h"
#include "render/phantom_grid.h"
#include "render/volume.h"

namespace filosim {

struct LabelMasks {
  VolumeU16 cells;      ///< cell label per voxel, 0 = background
  VolumeU16 filopodia;  ///< filopodium label per voxel, 0 = none
  long tie_voxels = 0;  ///< voxels claimed by two cells (or two filopodia)
};

/// `grid`: the output voxel grid (domain.min, microscope.voxel_size, microscope.size).
LabelMasks rasterize_labels(const Geometry& geometry, const Frame& frame,
                            const VoxelGridGeometry& grid);

}  // namespace filosim
