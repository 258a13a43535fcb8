#pragma once
// What every stage of a run shares: the scene, its geometry, the output folder, the clock.
#include <cstdio>
#include <filesystem>
#include <string>

#include "geometry/cell_geometry.h"
#include "pipeline/stage_clock.h"
#include "render/phantom_grid.h"
#include "scene/scene.h"

namespace filosim::pipeline_internal {

struct RunContext {
  const Scene& scene;
  const Geometry& geometry;
  std::filesystem::path out;
  StageClock& clock;

  /// Frame numbers have 3 digits, 4 when there are more than 1000 frames (docs/outputs.md).
  std::string frame_number(int frame) const {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, scene.info.frames > 1000 ? "%04d" : "%03d", frame);
    return buffer;
  }
  /// The grid of the frames and masks: domain.min, microscope.voxel_size, microscope.size.
  VoxelGridGeometry output_grid() const {
    return {scene.info.domain_min_um, scene.microscope.voxel_size_um, scene.microscope.size};
  }
  std::filesystem::path sequence_folder() const { return out / scene.output.sequence; }
  std::filesystem::path ground_truth_folder() const {
    return out / (scene.output.sequence + "_GT");
  }
};

}  // namespace filosim::pipeline_internal
