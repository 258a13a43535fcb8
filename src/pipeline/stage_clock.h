#pragma once
// Calls and wall time per stage, for run.json's "stages" and "wall_seconds".
#include <map>
#include <string>

#include "common/stopwatch.h"

namespace filosim {

struct StageStats {
  long calls = 0;
  double seconds = 0.0;
};

class StageClock {
 public:
  /// Registers a stage with zero calls (a built stage appears in run.json even if never run).
  void declare(const std::string& name) { stats_.try_emplace(name); }
  /// One call of a stage taking `seconds`.
  void add(const std::string& name, double seconds) {
    StageStats& s = stats_[name];
    ++s.calls;
    s.seconds += seconds;
  }
  /// Time a stage spends outside its calls (setting up, closing its files at the end of the
  /// run), so that "calls" counts frames or steps only.
  void add_overhead(const std::string& name, double seconds) { stats_[name].seconds += seconds; }
  /// Replaces a stage's figures with totals measured elsewhere (the microscope's own clock).
  void set(const std::string& name, long calls, double seconds) {
    stats_[name] = StageStats{calls, seconds};
  }
  const std::map<std::string, StageStats>& stats() const { return stats_; }
  /// Visits every stage's figures, for a checkpoint (common/state_archive.h).
  template <class Archive>
  void persist_run_state(Archive& archive) {
    archive(stats_);
  }

 private:
  std::map<std::string, StageStats> stats_;
};

/// Times one call of a stage (or, with `call` false, its overhead): RAII, added to the clock
/// when it goes out of scope.
class ScopedStage {
 public:
  ScopedStage(StageClock& clock, std::string name, bool call = true)
      : clock_(clock), name_(std::move(name)), call_(call) {}
  ~ScopedStage() {
    if (call_) {
      clock_.add(name_, watch_.seconds());
    } else {
      clock_.add_overhead(name_, watch_.seconds());
    }
  }
  ScopedStage(const ScopedStage&) = delete;
  ScopedStage& operator=(const ScopedStage&) = delete;

 private:
  StageClock& clock_;
  std::string name_;
  bool call_;
  Stopwatch watch_;
};

}  // namespace filosim
