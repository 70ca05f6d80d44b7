#pragma once
// A digest of a simulation's state, to compare runs bit for bit: the checkpoints' checksum
// (FNV-1a, io/checkpoint.hpp) over the bytes of every present particle's position, velocity and
// angular velocity (and orientation for clumps), the time and the step count.
#include <pebble/io/checkpoint.hpp>
#include <pebble/simulation.hpp>

#include <cstdint>
#include <string>

namespace pebble::test {

template <class Sim>
std::uint64_t state_digest(const Sim& sim) {
  std::string bytes;
  const auto add = [&](const auto& value) {
    bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
  };
  for (const particle_id p : sim.particles()) {
    add(sim.position(p));
    add(sim.velocity(p));
    add(sim.angular_velocity(p));
    if constexpr (Sim::has_orientation) add(sim.orientation(p));  // a vec3 or a quaternion
  }
  add(sim.time());
  add(sim.steps());
  return io::checkpoint_detail::checksum(bytes);
}

}  // namespace pebble::test
