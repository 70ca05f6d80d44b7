#pragma once
// Whether an observer meets a step for the first time. run and run_until call their observers
// before their first step as well as after every step, so a second run, or a run resumed from a
// checkpoint, calls them again at the state the last one ended at. An observer that writes or
// sums something at every call asks first(sim.steps()) and does it once per step: a series
// split into runs, or interrupted and resumed, is the series of one run.
#include <cstdint>

namespace pebble {

class once_per_step {
 public:
  /// True unless the last call was at the same step.
  bool first(std::uint64_t step) noexcept {
    if (seen_ && step == last_) return false;
    seen_ = true;
    last_ = step;
    return true;
  }

  /// Writes or reads the last step met (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(last_, seen_);
  }

 private:
  std::uint64_t last_ = 0;
  bool seen_ = false;
};

}  // namespace pebble
