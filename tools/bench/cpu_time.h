#pragma once
// The timing of the single-process benchmarks here: process CPU time, not wall time (the build
// machines are shared, and every thread a call starts, CHOLMOD's OpenMP regions included, is
// counted).
#include <algorithm>
#include <ctime>
#include <functional>
#include <vector>

namespace filosim::bench {

/// Median over `repeats` batches of `batch` calls of f's process CPU time per call [s].
inline double median_cpu_seconds(int repeats, const std::function<void()>& f, int batch = 1) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const std::clock_t start = std::clock();
    for (int b = 0; b < batch; ++b) f();
    t.push_back(static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / batch);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace filosim::bench
