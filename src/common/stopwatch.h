#pragma once
// Wall-clock timing of stages and phases (run.json "stages" and "wall_seconds").
#include <chrono>

namespace filosim {

class Stopwatch {
 public:
  Stopwatch() : start_(clock::now()) {}
  void restart() { start_ = clock::now(); }
  double seconds() const { return std::chrono::duration<double>(clock::now() - start_).count(); }

 private:
  using clock = std::chrono::steady_clock;
  clock::time_point start_;
};

}  // namespace filosim
