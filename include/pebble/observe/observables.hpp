#pragma once
// Bulk observables of a simulation: kinetic energies, momenta, contacts and overlaps.
#include <pebble/core/vec3.hpp>

#include <algorithm>
#include <cstddef>

namespace pebble {

struct observables {
  double time = 0;                       ///< s
  double kinetic_translational = 0;      ///< sum m v^2 / 2 [J]
  double kinetic_rotational = 0;         ///< sum L . w / 2 [J]
  vec3 linear_momentum = vec3::Zero();   ///< sum m v [kg m/s]
  vec3 angular_momentum = vec3::Zero();  ///< about the origin, sum (x cross m v + L) [kg m^2/s]
  std::size_t particle_contacts = 0;     ///< touching element pairs of different bodies
  std::size_t wall_contacts = 0;         ///< touching element-wall pairs
  double max_overlap = 0;                ///< m
};

template <class Simulation>
observables observe(const Simulation& sim) {
  observables o;
  o.time = sim.time();
  const auto& b = sim.bodies();
  for (std::uint32_t i = 0; i < b.size(); ++i) {
    const double m = b.mass(i);
    o.kinetic_translational += 0.5 * m * b.velocity[i].squaredNorm();
    o.kinetic_rotational += b.rotational_energy(i);
    o.linear_momentum += m * b.velocity[i];
    o.angular_momentum += m * b.position[i].cross(b.velocity[i]) + b.spin_momentum(i);
  }
  sim.for_each_contact([&](const auto& c) {
    ++(c.on_wall() ? o.wall_contacts : o.particle_contacts);
    o.max_overlap = std::max(o.max_overlap, c.overlap);
  });
  return o;
}

}  // namespace pebble
