#pragma once
// at(t, action): an observer for simulation::run that calls action(sim) once, at the first
// call at or after simulated time t [s], with the simulation itself so that the action may
// change the scene (open a gate, start a rotation, remove an outlet's wall).
#include <pebble/core/error.hpp>

#include <type_traits>
#include <utility>

namespace pebble {

template <class Action>
class at_time {
 public:
  at_time(double time, Action action) : time_(time), action_(std::move(action)) {
    detail::require_non_negative("at: time", time);
  }

  template <class Simulation>
  void operator()(Simulation& sim) {
    if (!due(sim)) return;
    done_ = true;
    action_(sim);
  }
  /// Whether a call now would run the action (observe/scheduled.hpp).
  template <class Simulation>
  bool due(const Simulation& sim) const noexcept {
    // A part in 1e6 of a step of slack, as for every(): t = 0.05 is reached at the step that
    // lands on it up to round-off.
    return !done_ && sim.time() + 1e-6 * sim.time_step() >= time_;
  }
  bool done() const noexcept { return done_; }

  /// Writes or reads whether the action has run (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(done_);
  }

 private:
  double time_;
  Action action_;
  bool done_ = false;
};

template <class Action>
at_time<std::decay_t<Action>> at(double time, Action&& action) {
  return at_time<std::decay_t<Action>>(time, std::forward<Action>(action));
}

}  // namespace pebble
