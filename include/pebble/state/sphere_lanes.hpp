#pragma once
// The sphere body passes in lanes (core/lanes.hpp): sphere_bodies::advance, kick_correction and
// the two together (correct_and_advance) on `width` bodies at a time, for bundles with
// vector_contacts (config.hpp).
//
// The bodies stay stored as arrays of 3-vectors, read as packed batches (state/packed_lanes.hpp).
// Every update is component-wise and the same for x, y and z, so the batches need no
// transposition; a per-body scalar (1/m, 1/I) is spread over them, and gravity's components lie
// in a fixed pattern.
// Each component receives the scalar pass's operations in the scalar pass's order, so the two
// agree to the bit where the lanes compute as the scalar code does (no fused multiply-adds that
// one has and the other lacks). The squared displacement from the reference positions is
// formed per body, one body per lane after a fixed de-interleave, in the order of the scalar
// pass's squared norm; the finiteness checksum is summed lane-wise (its value is not used, only
// whether it is finite). A range's last bodies that fill no batch take the scalar pass.
#include <pebble/core/index_range.hpp>
#include <pebble/core/lanes.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/state/packed_lanes.hpp>
#include <pebble/state/sphere_bodies.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pebble::state {

#if PEBBLE_HAS_LANES

/// sphere_bodies::correct_and_advance over r, `width` bodies at a time.
template <bool Corrected, bool Keep>
typename sphere_bodies<Keep>::advance_report correct_and_advance_in_lanes(
    sphere_bodies<Keep>& bodies, double correction, double before, double drift_time, double after,
    const vec3& gravity, const std::vector<vec3>& reference, index_range r) noexcept
    requires(Keep || !Corrected) {
  using namespace packed_lanes;
  packed g = repeated(gravity);
  const double spin_time = before + after;
  batch largest(0.0), checksum(0.0);
  std::uint32_t i = r.first;
  for (; i + width <= r.last; i += width) {
    const packed inverse_mass = spread_scalars(bodies.inverse_mass, i);
    const packed inverse_inertia = spread_scalars(bodies.inverse_inertia, i);
    const packed force = packed::load(bodies.force, i), torque = packed::load(bodies.torque, i);
    const packed reference_position = packed::load(reference, i);
    packed position = packed::load(bodies.position, i), velocity = packed::load(bodies.velocity, i);
    packed spin = packed::load(bodies.angular_velocity, i);
    if constexpr (Corrected) {
      const packed previous_force = packed::load(bodies.previous.force, i);
      const packed previous_torque = packed::load(bodies.previous.torque, i);
      for (std::size_t k = 0; k < 3; ++k) {
        velocity.c[k] += correction * inverse_mass.c[k] * (force.c[k] - previous_force.c[k]);
        spin.c[k] += correction * inverse_inertia.c[k] * (torque.c[k] - previous_torque.c[k]);
      }
    }
    [[maybe_unused]] packed drift_velocity, drift_spin;
    packed offset;
    for (std::size_t k = 0; k < 3; ++k) {
      const batch a = g.c[k] + inverse_mass.c[k] * force.c[k];
      batch v = velocity.c[k] + before * a;
      position.c[k] += drift_time * v;
      velocity.c[k] = v + after * a;
      if constexpr (sphere_bodies<Keep>::separate_drift) {
        const batch alpha = inverse_inertia.c[k] * torque.c[k];
        drift_velocity.c[k] = v;
        drift_spin.c[k] = spin.c[k] + before * alpha;
        spin.c[k] += spin_time * alpha;
      } else {
        spin.c[k] += spin_time * inverse_inertia.c[k] * torque.c[k];
      }
      offset.c[k] = position.c[k] - reference_position.c[k];
      checksum += velocity.c[k] + spin.c[k];
    }
    position.store(bodies.position, i);
    velocity.store(bodies.velocity, i);
    spin.store(bodies.angular_velocity, i);
    // |d|^2 = (dx^2 + dy^2) + dz^2, the order of the scalar pass's squared norm.
    const batch dx = component<0>(offset), dy = component<1>(offset), dz = component<2>(offset);
    largest = xsimd::max(largest, (dx * dx + dy * dy) + dz * dz);
    if constexpr (sphere_bodies<Keep>::separate_drift) {
      drift_velocity.store(bodies.drifted.velocity, i);
      drift_spin.store(bodies.drifted.angular_velocity, i);
    }
  }
  alignas(64) double largest_of_lane[width];
  largest.store_aligned(largest_of_lane);
  const double moved = *std::max_element(largest_of_lane, largest_of_lane + width);
  typename sphere_bodies<Keep>::advance_report report{
      moved, std::isfinite(xsimd::hadd(checksum)) && std::isfinite(moved)};
  if (i < r.last)
    report.merge(bodies.template correct_and_advance<Corrected>(
        correction, before, drift_time, after, gravity, reference, {i, r.last}));
  return report;
}

/// sphere_bodies::advance over r, `width` bodies at a time.
template <bool Keep>
typename sphere_bodies<Keep>::advance_report advance_in_lanes(sphere_bodies<Keep>& bodies,
                                                              double before, double drift_time,
                                                              double after, const vec3& gravity,
                                                              const std::vector<vec3>& reference,
                                                              index_range r) noexcept {
  return correct_and_advance_in_lanes<false>(bodies, 0.0, before, drift_time, after, gravity,
                                             reference, r);
}

/// sphere_bodies::kick_correction over r, `width` bodies at a time.
template <bool Keep>
void kick_correction_in_lanes(sphere_bodies<Keep>& bodies, double h,
                              index_range r) noexcept requires Keep {
  using namespace packed_lanes;
  std::uint32_t i = r.first;
  for (; i + width <= r.last; i += width) {
    const packed inverse_mass = spread_scalars(bodies.inverse_mass, i);
    const packed inverse_inertia = spread_scalars(bodies.inverse_inertia, i);
    const packed force = packed::load(bodies.force, i), torque = packed::load(bodies.torque, i);
    const packed previous_force = packed::load(bodies.previous.force, i);
    const packed previous_torque = packed::load(bodies.previous.torque, i);
    packed velocity = packed::load(bodies.velocity, i);
    packed spin = packed::load(bodies.angular_velocity, i);
    for (std::size_t k = 0; k < 3; ++k) {
      velocity.c[k] += h * inverse_mass.c[k] * (force.c[k] - previous_force.c[k]);
      spin.c[k] += h * inverse_inertia.c[k] * (torque.c[k] - previous_torque.c[k]);
    }
    velocity.store(bodies.velocity, i);
    spin.store(bodies.angular_velocity, i);
  }
  if (i < r.last) bodies.kick_correction(h, {i, r.last});
}
#endif

}  // namespace pebble::state
