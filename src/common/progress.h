#pragma once
// A one-line progress bar on stderr (frames, steps, ETA), drawn only when stderr is a terminal
// and the run is not --quiet, and redrawn at most a few times a second.
#include <string>

#include "common/stopwatch.h"

namespace filosim {

class Progress {
 public:
  /// `total` units of work (e.g. frames); `enabled` false draws nothing.
  Progress(std::string label, long total, bool enabled);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// `done` of `total` units finished; `detail` is shown after the counts ("step 240/1420").
  void update(long done, const std::string& detail = {});
  /// Clears the line.
  void finish();

  /// Whether stderr is an interactive terminal.
  static bool stderr_is_terminal();

 private:
  std::string label_;
  long total_;
  bool enabled_;
  bool drawn_ = false;
  Stopwatch clock_;
  double last_draw_ = -1.0;
};

}  // namespace filosim
