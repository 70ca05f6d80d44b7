#pragma once
// Interrupts as a run's stopping condition: after catch_interrupts(), the first SIGINT (Ctrl-C)
// or SIGTERM sets a flag that interrupted() reads, so that a program can finish the step, write
// a checkpoint and end; a second one ends the program at once, as without the handler.
//
//   pebble::catch_interrupts();
//   sim.run_until([](const auto&) { return pebble::interrupted(); }, duration, observers...);
//   if (pebble::interrupted()) io::save_checkpoint(sim, file);
#include <atomic>
#include <csignal>

namespace pebble {

namespace interrupt_detail {
inline std::atomic<bool> requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler needs a lock-free flag");

extern "C" inline void on_signal(int signal) {
  if (requested.exchange(true)) {  // the second one: the default action
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}
}  // namespace interrupt_detail

/// Installs the handler for SIGINT and SIGTERM.
inline void catch_interrupts() {
  std::signal(SIGINT, interrupt_detail::on_signal);
  std::signal(SIGTERM, interrupt_detail::on_signal);
}

/// Whether SIGINT or SIGTERM has arrived since catch_interrupts().
inline bool interrupted() noexcept {
  return interrupt_detail::requested.load();
}

}  // namespace pebble
