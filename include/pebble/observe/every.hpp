#pragma once
// every(interval, f): an observer for simulation::run that calls f(sim) at t = 0 and then each
// time the simulated time has advanced by `interval`.
#include <pebble/core/archive.hpp>
#include <pebble/core/error.hpp>

#include <type_traits>
#include <utility>

namespace pebble {

template <class F>
class periodic {
 public:
  periodic(double interval, F f) : interval_(interval), f_(std::move(f)) {
    detail::require_positive("every: interval", interval);
  }

  /// Passes the simulation on as it is given: read-only, or changeable for an f that changes
  /// the scene.
  template <class Simulation>
  void operator()(Simulation& sim) {
    if (!due(sim)) return;
    f_(sim);
    while (next_ <= sim.time() + slack(sim)) next_ = interval_ * static_cast<double>(++calls_);
  }

  /// Whether a call now would call f (observe/scheduled.hpp).
  template <class Simulation>
  bool due(const Simulation& sim) const noexcept {
    return sim.time() + slack(sim) >= next_;
  }

  F& observer() noexcept { return f_; }

  /// Writes or reads when it calls next, and f's own state if f has any (checkpoints:
  /// core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(next_, calls_);
    if constexpr (detail::self_persisting<F, Archive>) a(f_);
  }

 private:
  /// Steps rarely land exactly on a multiple of the interval; allow a part in 1e6 of a step.
  template <class Simulation>
  static double slack(const Simulation& sim) noexcept {
    return 1e-6 * sim.time_step();
  }

  double interval_;
  F f_;
  double next_ = 0;
  unsigned long long calls_ = 0;
};

template <class F>
periodic<std::decay_t<F>> every(double interval, F&& f) {
  return periodic<std::decay_t<F>>(interval, std::forward<F>(f));
}

}  // namespace pebble
