#pragma once
// The element-element contact frame of both pair walks, over their number type (core/lanes.hpp:
// double in contact_pass.hpp, a batch in pair_lanes.hpp): from two touching elements' centres
// and radii and their bodies' motion to the contact frame and lever arms the laws and the loads
// need, in three steps (normal, levers, frame). Their results are taken into locals that are not
// const (core/lanes.hpp), which keeps them in registers. tests/laws/lanes.cpp and
// tests/bench/baseline_matches.cpp hold the two walks to the bit.
#include <pebble/core/lanes.hpp>
#include <pebble/detail/contact_kernel.hpp>
#include <pebble/rolling/geometry.hpp>
#include <pebble/simulation/contact_levers.hpp>
#include <pebble/state/sphere_bodies.hpp>

#include <tuple>
#include <type_traits>

namespace pebble::detail {

/// The bodies' velocities of the last drift, or none without SeparateDrift.
template <bool SeparateDrift, class Bodies>
state::drift_view drift_of([[maybe_unused]] const Bodies& bodies) noexcept {
  if constexpr (SeparateDrift)
    return bodies.drift_motions();
  else
    return {};
}

/// Two element spheres' centre offset x_j - x_i, its square, and whether they overlap: the test
/// every candidate pair takes before its frame is built.
struct element_gap {
  vec3 offset;
  double distance2;
  bool touching;
};
inline element_gap gap_between(const vec3& xi, double ri, const vec3& xj, double rj) noexcept {
  // Aggregate locals not const: core/lanes.hpp, "Locals that are not const".
  vec3 d = xj - xi;
  const double reach = ri + rj, distance2 = d.squaredNorm();
  return {d, distance2, distance2 < reach * reach};
}

template <class T, bool SingleElement>
using pair_levers = std::conditional_t<SingleElement, sphere_levers<T>, element_levers<T>>;

/// The normal and the scalars of a touching pair: n = offset / |offset|, delta = reach - |offset|,
/// R* = r_i r_j / reach, m* = 1 / mass_sum (mass_sum = 1/m_i + 1/m_j), with 1/|offset|, R* and
/// m* from one division.
template <class T>
struct pair_normal {
  vec3_of<T> normal;
  T overlap, effective_radius, effective_mass;
};
template <class T>
inline pair_normal<T> normal_of_pair(const vec3_of<T>& offset, const T& distance2,
                                     const T& radius_i, const T& radius_j,
                                     const T& mass_sum) noexcept {
  const T reach = radius_i + radius_j;
  const T distance = lane::sqrt(distance2);
  const T reciprocal = 1.0 / (distance * reach * mass_sum);
  return {offset * T(reach * mass_sum * reciprocal), reach - distance,
          radius_i * radius_j * distance * mass_sum * reciprocal, distance * reach * reciprocal};
}

/// The lever arms to the contact point x_c = x_i + (r_i - delta/2) n: a sphere's are
/// (r - delta/2) n exactly; a clump element's is (x_e - X) + (r_e - delta/2) n, X its body's
/// centre (element_i and the centres are read for clumps only).
template <bool SingleElement, class T>
inline pair_levers<T, SingleElement> levers_of_pair(
    const pair_normal<T>& g, const T& radius_i, const T& radius_j,
    [[maybe_unused]] const vec3_of<T>& element_i, [[maybe_unused]] const vec3_of<T>& centre_i,
    [[maybe_unused]] const vec3_of<T>& centre_j) noexcept {
  using vector = vec3_of<T>;
  if constexpr (SingleElement) {
    return {g.normal, radius_i - 0.5 * g.overlap, radius_j - 0.5 * g.overlap};
  } else {
    const vector arm_i = vector(element_i - centre_i) + T(radius_i - 0.5 * g.overlap) * g.normal;
    return {arm_i, vector(centre_i + arm_i) - centre_j};
  }
}

/// The contact frame of a touching pair from its normal, its levers and the two bodies' motion:
/// velocities and spins, those of the last drift (read only with SeparateDrift) and the
/// rolling shares (read only by models that use them).
template <class Rolling, bool SeparateDrift, class T, class Levers>
inline basic_contact_frame<T> frame_of_pair(
    const pair_normal<T>& g, const Levers& levers, const vec3_of<T>& velocity_i,
    const vec3_of<T>& spin_i, const vec3_of<T>& velocity_j, const vec3_of<T>& spin_j,
    [[maybe_unused]] const vec3_of<T>& drift_velocity_i, const vec3_of<T>& drift_spin_i,
    [[maybe_unused]] const vec3_of<T>& drift_velocity_j, const vec3_of<T>& drift_spin_j,
    [[maybe_unused]] const T& share_i, [[maybe_unused]] const T& share_j) noexcept {
  T shared_inverse_inertia(0.0), arm_length_i(0.0), arm_length_j(0.0);
  if constexpr (rolling::uses_contact_counts<Rolling>)
    shared_inverse_inertia = 2.0 * lane::max(share_i, share_j);
  if constexpr (rolling::uses_arm_lengths<Rolling>)
    std::tie(arm_length_i, arm_length_j) = levers.arm_lengths();
  vec3_of<T> drift_velocity = vec3_of<T>::Zero();  // read only with SeparateDrift
  if constexpr (SeparateDrift)
    drift_velocity =
        levers.relative_velocity(drift_velocity_i, drift_spin_i, drift_velocity_j, drift_spin_j);
  // One initialisation from values in registers: a frame assigned member by member stayed in
  // memory (3 % more instructions per step of the settled bed).
  return {g.normal,
          g.overlap,
          levers.relative_velocity(velocity_i, spin_i, velocity_j, spin_j),
          drift_velocity,
          g.effective_radius,
          g.effective_mass,
          spin_i,
          spin_j,
          drift_spin_i,
          drift_spin_j,
          shared_inverse_inertia,
          arm_length_i,
          arm_length_j};
}

}  // namespace pebble::detail
