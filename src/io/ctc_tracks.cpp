#include "io/ctc_tracks.h"

#include <algorithm>
#include <cassert>
#include <sstream>
#include <stdexcept>

namespace filosim {

TrackBook::TrackBook(int cells)
    : cells_(cells), next_label_(cells + 1), current_(cells, -1), previous_(cells, -1) {}

std::vector<int> TrackBook::observe(int frame, const std::vector<bool>& present) {
  if (static_cast<int>(present.size()) != cells_) {
    throw std::invalid_argument("TrackBook: one presence flag per cell expected");
  }
  if (last_frame_ >= 0 && frame != last_frame_ + 1) {
    throw std::invalid_argument("TrackBook: frames must be consecutive");
  }
  last_frame_ = frame;
  std::vector<int> labels(cells_, 0);
  for (int c = 0; c < cells_; ++c) {
    if (!present[c]) {
      if (current_[c] >= 0) {
        previous_[c] = current_[c];
        current_[c] = -1;
      }
      continue;
    }
    if (current_[c] < 0) {
      TrackRecord t;
      t.first_frame = frame;
      if (previous_[c] < 0 && std::none_of(tracks_.begin(), tracks_.end(),
                                           [&](const auto& r) { return r.label == c + 1; })) {
        t.label = c + 1;  // the cell's first appearance keeps the cell's label
      } else {
        t.label = next_label_++;
        t.parent = tracks_[static_cast<std::size_t>(previous_[c])].label;
      }
      tracks_.push_back(t);
      current_[c] = static_cast<int>(tracks_.size()) - 1;
    }
    TrackRecord& t = tracks_[static_cast<std::size_t>(current_[c])];
    t.last_frame = frame;
    labels[c] = t.label;
  }
  return labels;
}

std::string TrackBook::man_track_text() const {
  std::vector<TrackRecord> sorted = tracks_;
  std::sort(sorted.begin(), sorted.end(),
            [](const TrackRecord& a, const TrackRecord& b) { return a.label < b.label; });
  std::ostringstream out;
  for (const auto& t : sorted) {
    out << t.label << ' ' << t.first_frame << ' ' << t.last_frame << ' ' << t.parent << '\n';
  }
  return out.str();
}

}  // namespace filosim
