#pragma once
// Ground truth (stage output.labels; docs/outputs.md): per frame the cell masks (man_seg and
// man_track, labelled by track), the filopodium masks, the filopodium centrelines and the cell
// tracks; at the end man_track.txt, filopodia.json and tracks.csv.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "geometry/frame.h"
#include "io/ctc_tracks.h"
#include "pipeline/internal/run_context.h"
#include "render/label_raster.h"

namespace filosim {
class StateReader;
class StateWriter;
}  // namespace filosim

namespace filosim::pipeline_internal {

class LabelSink {
 public:
  explicit LabelSink(const RunContext& context);

  void consume(const Frame& frame);
  /// The cell mask of the last frame (null without masks), labelled by cell (not by track).
  const VolumeU16* last_cell_mask() const { return masks_ ? &masks_->cells : nullptr; }
  const LabelMasks* last_masks() const { return masks_ ? &*masks_ : nullptr; }
  void finish();

  long tie_voxels() const { return tie_voxels_; }
  /// Track-labelled cell masks and filopodium masks of the frames kept for previews (first,
  /// middle, last).
  const std::map<int, LabelMasks>& kept_masks() const { return kept_; }

  /// What the sink keeps over the run, for a checkpoint: the track book, the kept masks, the
  /// filopodium centrelines and tracks so far (docs/outputs.md, "Checkpoints and --resume").
  void save_run_state(StateWriter& out) const;
  void restore_run_state(StateReader& in);

 private:
  void write_masks(const Frame& frame);
  void record_filopodia(const Frame& frame);
  void record_tracks(const Frame& frame);
  template <class Archive>
  void persist_run_state(Archive& archive);

  const RunContext& context_;
  bool masks_on_;
  VoxelGridGeometry grid_;
  std::optional<TrackBook> tracks_;
  std::optional<LabelMasks> masks_;
  long tie_voxels_ = 0;
  std::map<int, LabelMasks> kept_;
  nlohmann::json filopodia_;
  std::ostringstream tracks_csv_;
};

}  // namespace filosim::pipeline_internal
