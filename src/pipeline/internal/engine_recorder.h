#pragma once
// What `filosim compare` measures of one engine's run, frame by frame, by the same geometric
// measures for both engines (docs/outputs.md, "Comparing the engines"):
// - interpenetration: the proximity detection of the scene's collision classes
//   (collision/scene_proximity.h) on the frame's meshes and centrelines, the deepest negative
//   surface-to-surface gap;
// - core lag: how far the centroid of each cell's core nodes (the FEM engine's core,
//   mechanics/tet_core.h, for both) is from where its trajectory puts it;
// - tip displacement: how far each filopodium's tip is from its rest position carried along
//   by its cell's core (bending, as seen from the moving cell);
// - the step records' contacts and total normal force, and the wall time of each frame;
// - the cell masks, kept (fem) or compared with the kept ones (rigid: Jaccard index).
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "collision/proximity_layer.h"
#include "pipeline/internal/run_observer.h"

namespace filosim::pipeline_internal {

struct FrameFigures {
  int frame = 0;
  double wall_s = 0.0;            ///< since the previous frame (frame 0: since the start)
  double mechanics_ms = 0.0;      ///< Σ ms_dynamics + ms_detection + ms_response of its steps
  double penetration_um = 0.0;    ///< deepest, >= 0
  double core_lag_um = 0.0;       ///< the largest over the cells
  double tip_mean_um = 0.0;       ///< mean over the filopodia
  double tip_max_um = 0.0;        ///< the largest over the filopodia
  double contacts_mean = 0.0;     ///< contact rows (fem) or points (rigid) per step
  double force_mean_pn = 0.0;     ///< total normal force per step, mean over the frame's steps
  std::optional<double> jaccard;  ///< cell masks against the other engine's (rigid run only)
};

class EngineRecorder : public RunObserver {
 public:
  /// `reference`: the other engine's recorder, whose masks this one compares with (null: keep
  /// this run's masks as the reference).
  EngineRecorder(const Scene& scene, const EngineRecorder* reference);
  ~EngineRecorder() override;

  void start(const Geometry& geometry) override;
  void step(const StepRecord& record) override;
  void frame(const Frame& frame, const VolumeU16* cell_mask) override;

  const std::vector<FrameFigures>& frames() const { return frames_; }
  /// The kept cell mask of a frame (reference runs only), null if none.
  const VolumeU16* mask(int frame) const;
  /// The last frame's cell mask (both runs), for the side-by-side preview.
  const std::optional<VolumeU16>& last_mask() const { return last_mask_; }

 private:
  const Scene& scene_;
  const EngineRecorder* reference_;
  const Geometry* geometry_ = nullptr;
  std::unique_ptr<ProximityLayer> proximity_;
  std::vector<std::vector<Eigen::Index>> cores_;
  std::vector<Vec3> rest_core_means_;
  std::vector<FrameFigures> frames_;
  std::map<int, VolumeU16> masks_;
  std::optional<VolumeU16> last_mask_;
  FrameFigures pending_;  ///< the steps of the frame being stepped
  int pending_steps_ = 0;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace filosim::pipeline_internal
