#pragma once
// The messages a run stops with when it blows up: where (the particle, the step, the time) and
// the probable cause. Particles are named by the index add() returned.
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/detail/particle_numbering.hpp>
#include <pebble/observe/energy_ledger.hpp>
#include <pebble/simulation/work_split.hpp>

#include <algorithm>
#include <cstdint>
#include <string>

namespace pebble::detail {

/// Where the run is when it fails: the step being taken and the time it started at.
struct run_position {
  std::uint64_t step;  ///< counted from 1
  double time;         ///< [s]
};

/// Names the first body whose position, velocity or angular velocity is not finite; when every
/// value is finite but their sum overflowed (velocities near 1e308), the fastest body.
template <class Bodies>
[[noreturn]] void report_non_finite(const Bodies& bodies, const particle_numbering& numbering,
                                    run_position at) {
  for (std::uint32_t b = 0; b < bodies.size(); ++b) {
    const vec3 &x = bodies.position[b], &v = bodies.velocity[b], &w = bodies.angular_velocity[b];
    if (is_finite(x) && is_finite(v) && is_finite(w)) continue;
    throw simulation_error(concat(
        "the state of particle #", numbering.particle_at(b), " became non-finite at step ", at.step,
        " (t = ", at.time, " s): position (", x.x(), ", ", x.y(), ", ", x.z(), "), velocity (",
        v.x(), ", ", v.y(), ", ", v.z(), "), angular velocity (", w.x(), ", ", w.y(), ", ", w.z(),
        "); the time step is probably too large for the contact stiffness"));
  }
  std::uint32_t fastest = 0;
  double largest = 0;
  for (std::uint32_t b = 0; b < bodies.size(); ++b) {
    const double size = std::max(bodies.velocity[b].cwiseAbs().maxCoeff(),
                                 bodies.angular_velocity[b].cwiseAbs().maxCoeff());
    if (size >= largest) {
      largest = size;
      fastest = b;
    }
  }
  const vec3 &v = bodies.velocity[fastest], &w = bodies.angular_velocity[fastest];
  throw simulation_error(
      concat("the velocities overflowed at step ", at.step, " (t = ", at.time, " s): particle #",
             numbering.particle_at(fastest), " has velocity (", v.x(), ", ", v.y(), ", ", v.z(),
             ") and angular velocity (", w.x(), ", ", w.y(), ", ", w.z(),
             "); a value given to the scene is absurd or the time step far too large"));
}

[[noreturn]] inline void report_overlap(const overlap_violation& violation,
                                        const particle_numbering& numbering, run_position at) {
  const std::string other = violation.j == contact_record::wall
                                ? std::string("a wall")
                                : concat("particle #", numbering.particle_at(violation.j));
  throw simulation_error(concat(
      "runaway overlap at step ", at.step, " (t = ", at.time, " s): particle #",
      numbering.particle_at(violation.i), " overlaps ", other, " by ", violation.overlap,
      " m, above the limit ", violation.limit,
      " m (overlap_limit times the smaller radius); the time step is too large or the contact "
      "too soft for the load"));
}

}  // namespace pebble::detail
