#include "render/phantom_grid.h"

#include <cmath>

#include "common/error.h"

namespace filosim {
namespace {

// The index along one axis, or -1 outside [0, n). Compared as doubles first so that far-away
// or NaN coordinates never reach an integer conversion.
int axis_index(double coordinate, double origin, double voxel, int n) {
  const double t = std::floor((coordinate - origin) / voxel);
  if (!(t >= 0.0) || !(t < static_cast<double>(n))) return -1;
  return static_cast<int>(t);
}

}  // namespace

std::int64_t VoxelGridGeometry::voxel_of(double x, double y, double z) const {
  const int i = axis_index(x, origin_um.x(), voxel_size_um.x(), size.x());
  const int j = axis_index(y, origin_um.y(), voxel_size_um.y(), size.y());
  const int k = axis_index(z, origin_um.z(), voxel_size_um.z(), size.z());
  if (i < 0 || j < 0 || k < 0) return -1;
  return linear_index(i, j, k);
}

Volume volume_on(const VoxelGridGeometry& grid) {
  return Volume(grid.size, grid.voxel_size_um, grid.origin_um);
}

VoxelGridGeometry phantom_grid_geometry(const SceneInfo& info, const MicroscopeSpec& microscope) {
  const SourceLocation where{"", 0, 0, "microscope.voxel_size"};
  if (!microscope.has_voxel_size || !(microscope.voxel_size_um.minCoeff() > 0.0)) {
    throw InputError(where, "the phantom needs a positive microscope.voxel_size");
  }
  if (!(microscope.oversampling.minCoeff() > 0)) {
    throw InputError({"", 0, 0, "microscope.oversampling"}, "must be positive on every axis");
  }
  Vec3i size = microscope.size;
  for (int a = 0; a < 3; ++a) {
    if (size[a] > 0) continue;
    // docs/scene-format.md: size defaults to domain / voxel_size (the loader resolves it; scenes
    // built in code may leave it 0).
    const double extent = info.domain_max_um[a] - info.domain_min_um[a];
    size[a] = static_cast<int>(std::ceil(extent / microscope.voxel_size_um[a] - 1e-9));
    if (!(size[a] > 0)) throw InputError({"", 0, 0, "scene.domain"}, "the domain is empty");
  }
  VoxelGridGeometry g;
  g.origin_um = info.domain_min_um;
  g.voxel_size_um = microscope.voxel_size_um.cwiseQuotient(microscope.oversampling.cast<double>());
  g.size = size.cwiseProduct(microscope.oversampling);
  return g;
}

}  // namespace filosim
