#include "common/interrupt.h"

#include <atomic>
#include <csignal>

namespace filosim {
namespace {
std::atomic<bool> g_interrupted{false};
// The first signal asks for a clean stop at the next check (the files written stay complete);
// a second one ends the process at once, for work that has no checks inside (meshing, a
// library call), where a user would otherwise wait with nothing happening.
extern "C" void on_signal(int signal_number) {
  if (g_interrupted.exchange(true)) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
  }
}
}  // namespace

void install_interrupt_handler() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupt_requested() { return g_interrupted.load(); }

void check_interrupt() {
  if (interrupt_requested()) throw Interrupted{};
}

}  // namespace filosim
