#pragma once
// Ctrl-C and SIGTERM handling: the first SIGINT or SIGTERM sets a flag that long loops poll, so
// a run stops between steps or frames with every written file complete (exit code 128 + the
// signal's number: 130, 143); a second one ends the process at once.
namespace filosim {

/// Installs the signal handlers (idempotent). Also ignores SIGXFSZ, so that a file-size limit
/// (ulimit -f) makes a write fail with an error the run reports, instead of killing it.
void install_interrupt_handler();
/// True once an interrupt was received.
bool interrupt_requested();
/// Throws Interrupted if an interrupt was received.
void check_interrupt();

struct Interrupted {
  int signal;  ///< the signal received first: SIGINT or SIGTERM
  /// "SIGINT" or "SIGTERM".
  const char* signal_name() const;
  /// The process's exit code for it, 128 + the signal's number (the shell's convention).
  int exit_code() const { return 128 + signal; }
};

}  // namespace filosim
