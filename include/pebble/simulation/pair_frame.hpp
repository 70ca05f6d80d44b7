#pragma once
// The one builder of element-element contact frames: from two touching elements' centres and
// radii and their bodies' motion to the contact frame and lever arms the laws and the loads
// need. The scalar walk of the contact pass and the lane kernel (pair_lanes.hpp) both call it,
// with T = double and T = a batch (core/lanes.hpp), so a contact's geometry and kinematics are
// written once.
#include <pebble/core/lanes.hpp>
#include <pebble/detail/contact_kernel.hpp>
#include <pebble/rolling/geometry.hpp>
#include <pebble/simulation/contact_levers.hpp>

#include <type_traits>

namespace pebble::detail {

/// What the frame of a touching pair is built from. Element i's values are those the scalar
/// walk keeps in registers across a row, so they are held by reference.
template <class T>
struct pair_state {
  const vec3_of<T>& offset;  ///< x_j - x_i of the element centres
  const T& distance2;        ///< |offset|^2 < reach^2
  const T& radius_i;
  const T& radius_j;
  const T& mass_sum;  ///< 1/m_i + 1/m_j of the bodies
  /// Element i's centre and both bodies' centres of mass (read for clumps only)
  const vec3_of<T>& element_i;
  const vec3_of<T>& centre_i;
  const vec3_of<T>& centre_j;
  const vec3_of<T>& velocity_i;
  const vec3_of<T>& spin_i;
  const vec3_of<T>& velocity_j;
  const vec3_of<T>& spin_j;
  /// The motion of the last drift (read only with SeparateDrift)
  const vec3_of<T>& drift_velocity_i;
  const vec3_of<T>& drift_spin_i;
  const vec3_of<T>& drift_velocity_j;
  const vec3_of<T>& drift_spin_j;
  /// Rolling shares (simulation/rolling_shares.hpp; read only by models that use them)
  const T& share_i;
  const T& share_j;
};

/// Two element spheres' centre offset x_j - x_i, its square, and whether they overlap: the test
/// every candidate pair takes before its frame is built.
struct element_gap {
  vec3 offset;
  double distance2;
  bool touching;
};
inline element_gap gap_between(const vec3& xi, double ri, const vec3& xj, double rj) noexcept {
  const vec3 d = xj - xi;
  const double reach = ri + rj, distance2 = d.squaredNorm();
  return {d, distance2, distance2 < reach * reach};
}

template <class T, bool SingleElement>
using pair_levers = std::conditional_t<SingleElement, sphere_levers<T>, element_levers<T>>;

template <class T, bool SingleElement>
struct pair_contact {
  basic_contact_frame<T> frame;
  pair_levers<T, SingleElement> levers;
};

/// The frame and lever arms of a touching pair: n = offset / |offset|, delta = reach - |offset|,
/// R* = r_i r_j / reach, m* = 1 / mass_sum, with 1/|offset|, R* and m* from one division; the
/// contact point x_c = x_i + (r_i - delta/2) n. A sphere's arms are (r - delta/2) n exactly; a
/// clump element's arm is (x_e - X) + (r_e - delta/2) n.
template <class Rolling, bool SingleElement, bool SeparateDrift, class T>
inline pair_contact<T, SingleElement> pair_contact_of(const pair_state<T>& s) noexcept {
  using vector = vec3_of<T>;
  const T reach = s.radius_i + s.radius_j;
  const T distance = lane::sqrt(s.distance2);
  const T overlap = reach - distance;
  const T reciprocal = 1.0 / (distance * reach * s.mass_sum);
  const vector n = s.offset * T(reach * s.mass_sum * reciprocal);
  pair_contact<T, SingleElement> c;
  if constexpr (SingleElement) {
    c.levers = {n, s.radius_i - 0.5 * overlap, s.radius_j - 0.5 * overlap};
  } else {
    const vector arm_i = vector(s.element_i - s.centre_i) + T(s.radius_i - 0.5 * overlap) * n;
    c.levers = {arm_i, vector(s.centre_i + arm_i) - s.centre_j};
  }
  basic_contact_frame<T>& f = c.frame;
  f.normal = n;
  f.overlap = overlap;
  f.relative_velocity = c.levers.relative_velocity(s.velocity_i, s.spin_i, s.velocity_j, s.spin_j);
  f.effective_radius = s.radius_i * s.radius_j * distance * s.mass_sum * reciprocal;
  f.effective_mass = distance * reach * reciprocal;
  f.angular_velocity_i = s.spin_i;
  f.angular_velocity_j = s.spin_j;
  if constexpr (rolling::uses_contact_counts<Rolling>)
    f.shared_inverse_inertia = 2.0 * lane::max(s.share_i, s.share_j);
  if constexpr (rolling::uses_arm_lengths<Rolling>) {
    const auto [length_i, length_j] = c.levers.arm_lengths();
    f.arm_length_i = length_i;
    f.arm_length_j = length_j;
  }
  if constexpr (SeparateDrift) {
    f.drift_velocity = c.levers.relative_velocity(s.drift_velocity_i, s.drift_spin_i,
                                                  s.drift_velocity_j, s.drift_spin_j);
    f.drift_angular_velocity_i = s.drift_spin_i;
    f.drift_angular_velocity_j = s.drift_spin_j;
  }
  return c;
}

}  // namespace pebble::detail
