#include "common/interrupt.h"

#include <atomic>
#include <csignal>

namespace filosim {
namespace {
// The signal received first, 0 before any.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "used in a signal handler");
// The first signal asks for a clean stop at the next check (the files written stay complete);
// a second one ends the process at once, for work that has no checks inside (meshing, a
// library call), where a user would otherwise wait with nothing happening.
extern "C" void on_signal(int signal_number) {
  int none = 0;
  if (!g_signal.compare_exchange_strong(none, signal_number)) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
  }
}
}  // namespace

void install_interrupt_handler() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGXFSZ, SIG_IGN);
}

bool interrupt_requested() { return g_signal.load() != 0; }

void check_interrupt() {
  if (const int s = g_signal.load(); s != 0) throw Interrupted{s};
}

const char* Interrupted::signal_name() const { return signal == SIGTERM ? "SIGTERM" : "SIGINT"; }

}  // namespace filosim
