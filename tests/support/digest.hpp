#pragma once
// A digest of a simulation's state, to compare runs bit for bit: FNV-1a over the bytes of every
// present particle's position, velocity and angular velocity (and orientation for clumps), the
// time and the step count.
#include <pebble/simulation.hpp>

#include <cstdint>
#include <cstring>

namespace pebble::test {

inline void digest_bytes(std::uint64_t& h, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < size; ++k) {
    h ^= bytes[k];
    h *= 1099511628211ull;
  }
}

template <class Sim>
std::uint64_t state_digest(const Sim& sim) {
  std::uint64_t h = 14695981039346656037ull;
  for (const particle_id p : sim.particles()) {
    const vec3 values[] = {sim.position(p), sim.velocity(p), sim.angular_velocity(p)};
    digest_bytes(h, values, sizeof values);
    if constexpr (Sim::has_orientation) {
      const auto& q = sim.orientation(p);  // a vec3 or a quaternion: plain doubles
      digest_bytes(h, &q, sizeof q);
    }
  }
  const double t = sim.time();
  const std::uint64_t n = sim.steps();
  digest_bytes(h, &t, sizeof t);
  digest_bytes(h, &n, sizeof n);
  return h;
}

}  // namespace pebble::test
