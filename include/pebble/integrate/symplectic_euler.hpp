#pragma once
// Symplectic (semi-implicit) Euler: v_{n+1} = v_n + dt a(x_n, v_n), x_{n+1} = x_n + dt v_{n+1}.
// First order, one force evaluation per step, no stored loads.
#include <string_view>

namespace pebble::integrate {

struct symplectic_euler {
  static constexpr int order = 1;
  static constexpr bool keeps_previous_loads = false;
  static constexpr std::string_view name = "symplectic_euler";

  template <class System>
  static void step(System& s, double dt) {
    s.advance(dt, dt, 0);  // v_{n+1} = v_n + dt a_n, x_{n+1} = x_n + dt v_{n+1}
    s.evaluate_loads(dt);  // springs advance by v_{n+1} dt, the drift velocity
  }
};

}  // namespace pebble::integrate
