#pragma once
// Velocity Verlet (kick-drift-kick). Velocity-dependent forces (damping, friction, rolling) are
// evaluated with the velocity predicted at the end of the step, v_n + dt a_n, and the second
// half kick is then corrected to use the new acceleration: the step is second order for damped
// contacts too, while for position-only forces it is exactly the symplectic Verlet scheme.
// Evaluating at the half-step velocity, as many DEM codes do, would make damping first order.
#include <string_view>

namespace pebble::integrate {

struct velocity_verlet {
  static constexpr int order = 2;
  static constexpr bool keeps_previous_loads = true;
  static constexpr std::string_view name = "velocity_verlet";

  template <class System>
  static void step(System& s, double dt) {
    // v_{n+1/2} = v_n + dt/2 a_n,  x_{n+1} = x_n + dt v_{n+1/2},  v* = v_{n+1/2} + dt/2 a_n
    s.advance(dt / 2, dt, dt / 2);
    s.evaluate_loads(dt);  // a_{n+1} = a(x_{n+1}, v*); springs advance by v_{n+1/2} dt
    s.correct(dt / 2);     // v_{n+1} = v_{n+1/2} + dt/2 a_{n+1}
  }
};

}  // namespace pebble::integrate
