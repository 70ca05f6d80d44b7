#pragma once
// A scheduled observer of simulation::run says when it is next due: o.due(sim) is true when
// calling o(sim) now would act. It may read sim.time(), sim.steps(), sim.time_step(), its own
// state and a clock, nothing else of the simulation: run asks it between steps whose
// velocities are not yet final. pebble::every, pebble::at, pebble::progress_line and
// io::checkpoints are scheduled; when all of a run's observers are, run takes the steps
// between their calls as step(n) does (simulation.hpp) and calls only those due.
#include <concepts>
#include <type_traits>

namespace pebble {

template <class Observer, class Simulation>
concept scheduled_observer = requires(const std::remove_cvref_t<Observer>& o,
                                      const Simulation& sim) {
  { o.due(sim) } -> std::convertible_to<bool>;
};

}  // namespace pebble
