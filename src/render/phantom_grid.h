#pragma once
// The phantom's voxel grid: the output grid refined by microscope.oversampling per axis (paper
// Sect. 2.4: a phantom voxel's value is the number of fluorescent particles it holds). The
// phantom itself is a Volume (render/volume.h) on this grid.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/types.h"
#include "render/volume.h"
#include "scene/scene.h"

namespace filosim {

/// Where the voxels of a regular grid lie: voxel (i, j, k) covers the world box
/// origin + [i, j, k] · voxel_size to origin + [i+1, j+1, k+1] · voxel_size (docs/outputs.md).
struct VoxelGridGeometry {
  Vec3 origin_um = Vec3::Zero();      ///< lower corner of voxel (0, 0, 0) [µm]
  Vec3 voxel_size_um = Vec3::Ones();  ///< edge lengths [µm], > 0
  Vec3i size = Vec3i::Zero();         ///< voxels per axis, >= 0

  std::int64_t voxel_count() const {
    return std::int64_t{size.x()} * std::int64_t{size.y()} * std::int64_t{size.z()};
  }
  /// Linear index, x fastest, then y, then z (the TIFF page order: pages are z slices).
  std::int64_t linear_index(int i, int j, int k) const {
    return (std::int64_t{k} * size.y() + j) * size.x() + i;
  }
  /// The voxel containing world point p, or -1 when p lies outside the grid (or is NaN).
  std::int64_t voxel_of(double x, double y, double z) const;
};

/// The phantom grid of a scene: domain.min as origin, voxel_size / oversampling, and
/// size · oversampling voxels. Throws InputError if the microscope has no voxel size.
VoxelGridGeometry phantom_grid_geometry(const SceneInfo& info, const MicroscopeSpec& microscope);

/// A zero float32 volume on the grid (values in linear_index order).
Volume volume_on(const VoxelGridGeometry& grid);

}  // namespace filosim
