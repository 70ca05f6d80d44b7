#pragma once
// What a removal took out of a simulation (simulation::remove_particles, insert/removal.hpp).
#include <cstddef>

namespace pebble {

struct removed_particles {
  std::size_t count = 0;
  double mass = 0;  ///< [kg]
  removed_particles& operator+=(const removed_particles& o) noexcept {
    count += o.count;
    mass += o.mass;
    return *this;
  }
};

}  // namespace pebble
