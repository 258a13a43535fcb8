#include "common/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace filosim {

Progress::Progress(std::string label, long total, bool enabled)
    : label_(std::move(label)), total_(std::max(1L, total)), enabled_(enabled) {}

Progress::~Progress() { finish(); }

bool Progress::stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

void Progress::update(long done, const std::string& detail) {
  if (!enabled_) return;
  const double now = clock_.seconds();
  if (done < total_ && now - last_draw_ < 0.2) return;
  last_draw_ = now;
  constexpr int kWidth = 30;
  const double fraction = std::clamp(static_cast<double>(done) / total_, 0.0, 1.0);
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  std::string eta = "--:--";
  if (done > 0 && done < total_) {
    const long left = static_cast<long>(now / done * (total_ - done));
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%02ld:%02ld", left / 60, left % 60);
    eta = buffer;
  }
  std::fprintf(stderr, "\r\033[K%s [%s] %ld/%ld %s  ETA %s", label_.c_str(), bar.c_str(), done,
               total_, detail.c_str(), eta.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::finish() {
  if (!drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace filosim
