#pragma once
// Inverse inertia of a rigid body in the space frame, from its principal moments and its
// orientation: w = I^-1 L. An axisymmetric body is described by its axis a alone,
// I^-1 = (1/I_t)(1 - a a^T) + (1/I_a) a a^T; a general one by a unit quaternion q (body to
// space) and its principal moments, I^-1 = R diag(1/I_k) R^T.
#include <pebble/core/vec3.hpp>

#include <Eigen/Geometry>

namespace pebble::integrate::rotation {

using quaternion = Eigen::Quaterniond;

/// 1/I_a and 1/I_t of an axisymmetric body [1/(kg m^2)].
struct axial_inverse_inertia {
  double axial = 0;
  double transverse = 0;
};

/// Over doubles (vec3, axial_inverse_inertia) or lanes (lane vectors, and both moments in lanes:
/// state/clump_lanes.hpp).
template <class Vector, class Inverse>
Vector angular_velocity(const Vector& axis, const Vector& momentum, const Inverse& inv) noexcept {
  return inv.transverse * momentum + (inv.axial - inv.transverse) * momentum.dot(axis) * axis;
}

inline vec3 angular_velocity(const quaternion& q, const vec3& momentum,
                             const vec3& inverse_principal) noexcept {
  return q * inverse_principal.cwiseProduct(q.conjugate() * momentum);
}

/// Rotational kinetic energy L . w / 2 [J].
template <class Orientation, class Inverse>
double rotational_energy(const Orientation& o, const vec3& momentum, const Inverse& inv) noexcept {
  return 0.5 * momentum.dot(angular_velocity(o, momentum, inv));
}

}  // namespace pebble::integrate::rotation
