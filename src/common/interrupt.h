#pragma once
// Ctrl-C handling: the first SIGINT/SIGTERM sets a flag that long loops poll, so a run stops
// between steps or frames with every written file complete (exit code 130).
namespace filosim {

/// Installs the signal handlers (idempotent).
void install_interrupt_handler();
/// True once an interrupt was received.
bool interrupt_requested();
/// Throws Interrupted if an interrupt was received.
void check_interrupt();

struct Interrupted {};

}  // namespace filosim
