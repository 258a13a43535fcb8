#pragma once
// Track labels in the Cell Tracking Challenge convention (docs/outputs.md, ground truth).
//
// A cell's track covers the frames in which its mask has voxels. A cell that leaves the imaged
// volume and comes back continues under a new label whose parent is its previous label, so that
// every listed label is present in each frame of its range and nowhere else.
#include <string>
#include <vector>

namespace filosim {

struct TrackRecord {
  int label = 0;        ///< as written into the masks
  int first_frame = 0;  ///< B
  int last_frame = 0;   ///< E
  int parent = 0;       ///< P, 0 = none
};

class TrackBook {
 public:
  /// `cells` cells labelled 1..cells (a cell's first track uses its own label).
  explicit TrackBook(int cells);

  /// Frames must be observed in increasing order, consecutively from the first. `present[c]`
  /// says whether cell c+1 has voxels in this frame; returns the label to write for each cell
  /// in this frame (0 where absent).
  std::vector<int> observe(int frame, const std::vector<bool>& present);

  const std::vector<TrackRecord>& tracks() const { return tracks_; }
  /// man_track.txt: one "L B E P" line per track, in label order.
  std::string man_track_text() const;

  /// Visits the book's state, for a checkpoint (common/state_archive.h).
  template <class Archive>
  void persist_run_state(Archive& archive) {
    archive(cells_)(next_label_)(last_frame_)(current_)(previous_)(tracks_);
  }

 private:
  int cells_;
  int next_label_;
  int last_frame_ = -1;
  std::vector<int> current_;   ///< per cell: index into tracks_ of its open track, −1 if none
  std::vector<int> previous_;  ///< per cell: index of its last closed track, −1 if none
  std::vector<TrackRecord> tracks_;
};

}  // namespace filosim
