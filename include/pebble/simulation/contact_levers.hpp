#pragma once
// The lever arms of a pair contact, from each body's centre to the contact point
// x_c = x_i + (r_i - delta/2) n, and what they do: the velocity of i's material point at x_c
// relative to j's, and the torques of the force on i. A sphere's arms lie along the normal
// (l_i n and -l_j n with l = r - delta/2), so w x arm = l (w x n): one cross product serves both
// bodies, for a velocity and for a torque. A clump element's arm is a general vector.
#include <pebble/core/vec3.hpp>

#include <utility>

namespace pebble::detail {

/// Arms of two spheres: l_i n from i's centre, -l_j n from j's.
struct sphere_levers {
  vec3 normal;
  double length_i, length_j;

  /// (v_i + w_i x arm_i) - (v_j + w_j x arm_j).
  vec3 relative_velocity(const vec3& vi, const vec3& wi, const vec3& vj,
                         const vec3& wj) const noexcept {
    return (vi - vj) + (length_i * wi + length_j * wj).cross(normal);
  }
  /// The torque of force f on i about i's centre, and the torque that -f on j takes from j.
  std::pair<vec3, vec3> torques(const vec3& f) const noexcept {
    const vec3 turn = normal.cross(f);
    return {length_i * turn, -length_j * turn};
  }
  vec3 arm_i() const noexcept { return length_i * normal; }
  std::pair<double, double> arm_lengths() const noexcept { return {length_i, length_j}; }
};

/// Arms of two clump elements, general vectors from their bodies' centres.
struct element_levers {
  vec3 from_i, from_j;  ///< the arms from i's and from j's centre

  vec3 relative_velocity(const vec3& vi, const vec3& wi, const vec3& vj,
                         const vec3& wj) const noexcept {
    return (vi + wi.cross(from_i)) - (vj + wj.cross(from_j));
  }
  std::pair<vec3, vec3> torques(const vec3& f) const noexcept {
    return {from_i.cross(f), from_j.cross(f)};
  }
  vec3 arm_i() const noexcept { return from_i; }
  std::pair<double, double> arm_lengths() const noexcept { return {from_i.norm(), from_j.norm()}; }
};

}  // namespace pebble::detail
