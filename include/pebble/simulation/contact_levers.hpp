#pragma once
// The lever arms of a pair contact, from each body's centre to the contact point
// x_c = x_i + (r_i - delta/2) n, and what they do: the velocity of i's material point at x_c
// relative to j's, and the torques of the force on i. A sphere's arms lie along the normal
// (l_i n and -l_j n with l = r - delta/2), so w x arm = l (w x n): one cross product serves both
// bodies, for a velocity and for a torque. A clump element's arm is a general vector. Written over
// the number type T (core/lanes.hpp).
#include <pebble/core/lanes.hpp>

#include <utility>

namespace pebble::detail {

/// Arms of two spheres: l_i n from i's centre, -l_j n from j's.
template <class T = double>
struct sphere_levers {
  using vector = vec3_of<T>;
  vector normal;
  T length_i, length_j;

  /// (v_i + w_i x arm_i) - (v_j + w_j x arm_j).
  vector relative_velocity(const vector& vi, const vector& wi, const vector& vj,
                           const vector& wj) const noexcept {
    return (vi - vj) + vector(length_i * wi + length_j * wj).cross(normal);
  }
  /// The torque of force f on i about i's centre, and the torque that -f on j takes from j.
  std::pair<vector, vector> torques(const vector& f) const noexcept {
    vector turn = normal.cross(f);
    return {length_i * turn, -length_j * turn};
  }
  vector arm_i() const noexcept { return length_i * normal; }
  std::pair<T, T> arm_lengths() const noexcept { return {length_i, length_j}; }
};

/// Arms of two clump elements, general vectors from their bodies' centres.
template <class T = double>
struct element_levers {
  using vector = vec3_of<T>;
  vector from_i, from_j;  ///< the arms from i's and from j's centre

  vector relative_velocity(const vector& vi, const vector& wi, const vector& vj,
                           const vector& wj) const noexcept {
    return vector(vi + wi.cross(from_i)) - vector(vj + wj.cross(from_j));
  }
  std::pair<vector, vector> torques(const vector& f) const noexcept {
    return {from_i.cross(f), from_j.cross(f)};
  }
  vector arm_i() const noexcept { return from_i; }
  std::pair<T, T> arm_lengths() const noexcept { return {from_i.norm(), from_j.norm()}; }
};

/// Lever arm from a body centre to the contact point x_c = x_e + (r_e - delta/2) n of its
/// element e. A sphere's element centre is its body centre, so its arm is (r - delta/2) n
/// exactly; written generally, x_e - X would cost a subtraction that floating point cannot
/// fold away.
template <bool SingleElement>
inline vec3 element_arm([[maybe_unused]] const vec3& element, [[maybe_unused]] const vec3& centre,
                        double radius, double overlap, const vec3& n) noexcept {
  if constexpr (SingleElement)
    return (radius - 0.5 * overlap) * n;
  else
    return (element - centre) + (radius - 0.5 * overlap) * n;
}

}  // namespace pebble::detail
