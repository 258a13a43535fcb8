#pragma once
// A listener on a run (filosim compare): every step record and every frame as the outputs
// see it, with its cell mask.
#include "geometry/cell_geometry.h"
#include "geometry/frame.h"
#include "pipeline/pipeline.h"
#include "render/volume.h"
#include "sim/step_record.h"

namespace filosim::pipeline_internal {

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// Once, when the geometry is built (before any step).
  virtual void start(const Geometry& geometry) = 0;
  virtual void step(const StepRecord& record) = 0;
  /// `cell_mask`: labelled by cell, null when the run writes no masks.
  virtual void frame(const Frame& frame, const VolumeU16* cell_mask) = 0;
};

/// run_pipeline with a listener (may be null).
void run_scene(const Scene& scene, const RunOptions& options, RunObserver* observer);

}  // namespace filosim::pipeline_internal
