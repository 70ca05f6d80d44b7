#pragma once
// An observer that sums the wall-clock time a run spends stepping and the steps it takes, over
// the processes of an interrupted run: the checkpoint carries the sums, and a new process
// starts its own clock (the time between processes is not the run's).
#include <chrono>
#include <cstdint>
#include <optional>

namespace study {

class stepping_clock {
 public:
  template <class Simulation>
  void operator()(const Simulation& sim) {
    const auto now = std::chrono::steady_clock::now();
    if (last_ && sim.steps() > last_step_) {
      seconds_ += std::chrono::duration<double>(now - *last_).count();
      steps_ += static_cast<double>(sim.steps() - last_step_);
    }
    last_ = now;
    last_step_ = sim.steps();
  }
  template <class Archive>
  void persist(Archive& a) {
    a(seconds_, steps_);
  }
  double seconds() const noexcept { return seconds_; }
  double steps() const noexcept { return steps_; }

 private:
  double seconds_ = 0, steps_ = 0;
  std::optional<std::chrono::steady_clock::time_point> last_;
  std::uint64_t last_step_ = 0;
};

}  // namespace study
