#pragma once
// The sphere body passes in lanes (core/lanes.hpp): sphere_bodies::advance and kick_correction
// on `width` bodies at a time, for bundles with vector_contacts (config.hpp).
//
// The bodies stay stored as arrays of 3-vectors: `width` consecutive vectors are 3 x width
// consecutive doubles, read as three batches. Every update is component-wise and the same for
// x, y and z, so the batches need no transposition; a per-body scalar (1/m, 1/I) is spread over
// the three batches by a fixed permutation, and gravity's components lie in a fixed pattern.
// Each component receives the scalar pass's operations in the scalar pass's order, so the two
// agree to the bit where the lanes compute as the scalar code does (no fused multiply-adds that
// one has and the other lacks). The squared displacement from the reference positions is
// formed per body, one body per lane after a fixed de-interleave, in the order of the scalar
// pass's squared norm; the finiteness checksum is summed lane-wise (its value is not used, only
// whether it is finite). A range's last bodies that fill no batch take the scalar pass.
#include <pebble/core/index_range.hpp>
#include <pebble/core/lanes.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/state/sphere_bodies.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pebble::state {

#if PEBBLE_HAS_LANES
namespace sphere_lanes {

using batch = lane::batch;
inline constexpr std::size_t width = batch::size;
static_assert(sizeof(vec3) == 3 * sizeof(double), "vec3 arrays must be packed triples");

/// Lane l of the k-th batch of `width` packed vectors holds a component of vector
/// (k width + l) / 3.
template <std::size_t K>
struct owner_of_lane {
  static constexpr std::uint64_t get(std::size_t l, std::size_t n) { return (K * n + l) / 3; }
};
template <std::size_t K>
inline batch spread(const batch& per_body) noexcept {
  return xsimd::swizzle(
      per_body, xsimd::make_batch_constant<xsimd::batch<std::uint64_t>, owner_of_lane<K>>());
}

/// The three batches of the `width` vectors from vector i on.
struct packed {
  batch c[3];

  static packed load(const std::vector<vec3>& a, std::uint32_t i) noexcept {
    const double* p = a[i].data();
    return {{batch::load_unaligned(p), batch::load_unaligned(p + width),
             batch::load_unaligned(p + 2 * width)}};
  }
  void store(std::vector<vec3>& a, std::uint32_t i) const noexcept {
    double* p = a[i].data();
    for (std::size_t k = 0; k < 3; ++k) c[k].store_unaligned(p + k * width);
  }
};

/// Component K of the `width` packed vectors, one vector per lane: the vectors' component K
/// lies at packed place 3 l + K, in batch (3 l + K) / width at lane (3 l + K) % width.
template <std::size_t K, std::size_t S>
struct taken_from {
  static constexpr std::uint64_t get(std::size_t l, std::size_t n) {
    return (3 * l + K) / n == S ? (3 * l + K) % n : 0;
  }
};
template <std::size_t K, std::size_t S>
struct lies_in {
  static constexpr bool get(std::size_t l, std::size_t n) { return (3 * l + K) / n == S; }
};
template <std::size_t K>
inline batch component(const packed& p) noexcept {
  using index = xsimd::batch<std::uint64_t>;
  const batch from_0 =
      xsimd::swizzle(p.c[0], xsimd::make_batch_constant<index, taken_from<K, 0>>());
  const batch from_1 =
      xsimd::swizzle(p.c[1], xsimd::make_batch_constant<index, taken_from<K, 1>>());
  const batch from_2 =
      xsimd::swizzle(p.c[2], xsimd::make_batch_constant<index, taken_from<K, 2>>());
  return xsimd::select(
      xsimd::make_batch_bool_constant<batch, lies_in<K, 0>>(), from_0,
      xsimd::select(xsimd::make_batch_bool_constant<batch, lies_in<K, 1>>(), from_1, from_2));
}

/// A per-body scalar spread over the three batches of its bodies' vectors.
inline packed spread_scalars(const std::vector<double>& a, std::uint32_t i) noexcept {
  const batch per_body = batch::load_unaligned(&a[i]);
  return {{spread<0>(per_body), spread<1>(per_body), spread<2>(per_body)}};
}

/// A vector's components in the pattern of the packed batches.
inline packed repeated(const vec3& v) noexcept {
  alignas(64) double pattern[3 * width];
  for (std::size_t k = 0; k < 3 * width; ++k) pattern[k] = v[static_cast<Eigen::Index>(k % 3)];
  return {{batch::load_aligned(pattern), batch::load_aligned(pattern + width),
           batch::load_aligned(pattern + 2 * width)}};
}

}  // namespace sphere_lanes

/// sphere_bodies::advance over r, `width` bodies at a time.
template <bool Keep>
typename sphere_bodies<Keep>::advance_report advance_in_lanes(sphere_bodies<Keep>& bodies,
                                                              double before, double drift_time,
                                                              double after, const vec3& gravity,
                                                              const std::vector<vec3>& reference,
                                                              index_range r) noexcept {
  using namespace sphere_lanes;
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
      alignas(64) double v[3 * width], w[3 * width];
      for (std::size_t k = 0; k < 3; ++k) {
        drift_velocity.c[k].store_aligned(v + k * width);
        drift_spin.c[k].store_aligned(w + k * width);
      }
      // Copied double by double: a vector read across two batch stores would wait for both.
      for (std::size_t l = 0; l < width; ++l) {
        drift_motion& m = bodies.drifted.motion[i + l];
        for (Eigen::Index a = 0; a < 3; ++a) {
          m.velocity[a] = v[3 * l + static_cast<std::size_t>(a)];
          m.angular_velocity[a] = w[3 * l + static_cast<std::size_t>(a)];
        }
      }
    }
  }
  alignas(64) double largest_of_lane[width];
  largest.store_aligned(largest_of_lane);
  const double moved = *std::max_element(largest_of_lane, largest_of_lane + width);
  typename sphere_bodies<Keep>::advance_report report{
      moved, std::isfinite(xsimd::hadd(checksum)) && std::isfinite(moved)};
  if (i < r.last)
    report.merge(bodies.advance(before, drift_time, after, gravity, reference, {i, r.last}));
  return report;
}

/// sphere_bodies::kick_correction over r, `width` bodies at a time.
template <bool Keep>
void kick_correction_in_lanes(sphere_bodies<Keep>& bodies, double h,
                              index_range r) noexcept requires Keep {
  using namespace sphere_lanes;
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

/// The body passes an integrator's moves call: in lanes for spheres when asked for and
/// available, else the bodies' own.
template <bool Lanes, class Bodies>
auto advance_bodies(Bodies& bodies, double before, double drift_time, double after,
                    const vec3& gravity, const std::vector<vec3>& reference,
                    index_range r) noexcept {
#if PEBBLE_HAS_LANES
  if constexpr (Lanes && requires {
                  advance_in_lanes(bodies, before, drift_time, after, gravity, reference, r);
                })
    return advance_in_lanes(bodies, before, drift_time, after, gravity, reference, r);
  else
#endif
    return bodies.advance(before, drift_time, after, gravity, reference, r);
}
template <bool Lanes, class Bodies>
void correct_kick(Bodies& bodies, double h, index_range r) noexcept {
#if PEBBLE_HAS_LANES
  if constexpr (Lanes && requires { kick_correction_in_lanes(bodies, h, r); })
    kick_correction_in_lanes(bodies, h, r);
  else
#endif
    bodies.kick_correction(h, r);
}

}  // namespace pebble::state
