#pragma once
// A scheduled observer of simulation::run says when it is next due: o.due(sim) is true when
// calling o(sim) now would act, and reads only sim.time() and sim.steps() (run asks it between
// steps whose velocities are not yet final). pebble::every and pebble::at are scheduled; run
// takes the steps between the calls of scheduled observers as step(n) does (simulation.hpp).
#include <concepts>
#include <type_traits>

namespace pebble {

template <class Observer, class Simulation>
concept scheduled_observer = requires(const std::remove_cvref_t<Observer>& o,
                                      const Simulation& sim) {
  { o.due(sim) } -> std::convertible_to<bool>;
};

}  // namespace pebble
