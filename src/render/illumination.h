#pragma once
// Uneven illumination (docs/scene-format.md, [microscope] illumination.*): a z-invariant xy
// paraboloid, 1 at the centre of the frame and 1 − falloff at its corners,
//   I(x, y) = 1 − falloff · ((x − x_c)² + (y − y_c)²) / ((w / 2)² + (h / 2)²),
// w × h being the frame's extent in µm and (x_c, y_c) its centre; evaluated at voxel centres.
#include <string>
#include <vector>

#include "common/types.h"
#include "render/volume.h"

namespace filosim {

class Illumination {
 public:
  /// The field of `model` (only "paraboloid") for volumes of nx × ny voxels of `voxel_size_um`
  /// in xy. falloff in [0, 1). Throws InputError (microscope.illumination.*) otherwise.
  Illumination(const std::string& model, double falloff, int nx, int ny, const Vec3& voxel_size_um);

  /// volume ← volume · I (every z plane alike). volume must have the grid's nx, ny.
  void apply(Volume& volume) const;
  /// I at xy voxel (i, j).
  float at(int i, int j) const { return field_[static_cast<std::size_t>(j) * nx_ + i]; }

 private:
  int nx_ = 0;
  int ny_ = 0;
  std::vector<float> field_;  ///< nx × ny, x fastest
};

}  // namespace filosim
