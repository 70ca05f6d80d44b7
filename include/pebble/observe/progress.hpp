#pragma once
// A progress line for long runs: an observer printing, at most every `every_seconds` of wall
// time, the simulated time against the run's end, the steps per second since the last line and
// the estimated wall time left, on one line rewritten in place ("\r") when the stream is a
// terminal's or one line each otherwise. A host silences it by passing no stream.
#include <pebble/core/error.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ostream>

namespace pebble {

class progress_line {
 public:
  /// `end` is the simulated time the run ends at [s]; `out` null: silent.
  explicit progress_line(double end, std::ostream* out, double every_seconds = 2,
                         bool rewrite = false)
      : end_(end), out_(out), every_(every_seconds), rewrite_(rewrite) {
    detail::require_positive("progress_line: end", end);
    detail::require_positive("progress_line: every_seconds", every_seconds);
  }

  template <class Simulation>
  void operator()(const Simulation& sim) {
    if (!due(sim)) return;
    const auto now = clock::now();
    if (!started_) {
      started_ = true;
      last_ = now;
      last_steps_ = sim.steps();
      last_time_ = sim.time();
      return;
    }
    const double wall = std::chrono::duration<double>(now - last_).count();
    if (wall < every_) return;
    const double rate = static_cast<double>(sim.steps() - last_steps_) / wall;
    const double simulated_per_second = (sim.time() - last_time_) / wall;
    const double left = simulated_per_second > 0 ? (end_ - sim.time()) / simulated_per_second : 0;
    char line[160];
    std::snprintf(line, sizeof line, "t = %.4g / %.4g s (%.1f %%), %.3g steps/s, about %.0f s left",
                  sim.time(), end_, 100 * sim.time() / end_, rate, left > 0 ? left : 0.0);
    *out_ << line << (rewrite_ ? "   \r" : "\n") << std::flush;
    last_ = now;
    last_steps_ = sim.steps();
    last_time_ = sim.time();
    ++lines_;
  }

  /// Whether a call now would read the clock: every 64 steps only (observe/scheduled.hpp).
  template <class Simulation>
  bool due(const Simulation& sim) const noexcept {
    return out_ && sim.steps() % 64 == 0;
  }

  std::size_t lines() const noexcept { return lines_; }

 private:
  using clock = std::chrono::steady_clock;
  double end_;
  std::ostream* out_;
  double every_;
  bool rewrite_;
  bool started_ = false;
  clock::time_point last_;
  std::uint64_t last_steps_ = 0;
  double last_time_ = 0;
  std::size_t lines_ = 0;
};

}  // namespace pebble
