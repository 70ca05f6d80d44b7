#pragma once
// What differs between the two clump shapes in the bodies' state (state/clump_bodies.hpp): how
// an orientation is stored, checked and applied, the frame computed from it once per body, and
// the angular velocity and momentum through the principal inertia.
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/integrate/rotation/concept.hpp>
#include <pebble/integrate/rotation/inertia.hpp>
#include <pebble/shape/axisymmetric_clump.hpp>
#include <pebble/shape/clump.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

namespace pebble::state {

namespace rotation = pebble::integrate::rotation;

/// of(e) for each element e of a clump shape, in the shape's order.
template <class Shape, class Of>
auto of_elements(const Shape& s, Of&& of) {
  std::vector<std::decay_t<decltype(of(s.elements().front()))>> out;
  for (const auto& e : s.elements()) out.push_back(of(e));
  return out;
}

/// What differs between the two clump shapes: how an orientation is stored and applied.
template <class Shape>
struct clump_traits;

template <>
struct clump_traits<shape::axisymmetric_clump> {
  using orientation = vec3;  // the unit axis
  using inverse_inertia = rotation::axial_inverse_inertia;
  using offset = double;  // along the axis

  static std::vector<offset> offsets(const shape::axisymmetric_clump& s) {
    return of_elements(s, [](const auto& e) { return e.offset; });
  }
  static std::vector<double> radii(const shape::axisymmetric_clump& s) {
    return of_elements(s, [](const auto& e) { return e.radius; });
  }
  static inverse_inertia inverse(const shape::axisymmetric_clump& s, double density) {
    return {1 / (density * s.axial_inertia()), 1 / (density * s.transverse_inertia())};
  }
  static double largest(const inverse_inertia& inv) { return std::max(inv.axial, inv.transverse); }
  /// The unit axis along `axis`; throws for a zero or non-finite one.
  static orientation normalised(const std::string& where, const vec3& axis) {
    pebble::detail::require_finite_vector(where + " axis", axis);
    const double length = axis.norm();
    if (!(length > 0))
      throw invalid_parameter(
          pebble::detail::concat(where, " axis has length ", length, "; allowed range (0, inf)"));
    return axis / length;
  }
  static vec3 place(const vec3& centre, const orientation& axis, offset z) noexcept {
    return centre + z * axis;
  }
  /// What placing elements and deriving w need from an orientation, computed once per body.
  using frame = vec3;
  static const frame& frame_of(const orientation& axis) noexcept { return axis; }
  static vec3 place_in(const vec3& centre, const frame& axis, offset z) noexcept {
    return centre + z * axis;
  }
  /// w = I^-1 L, over doubles or lanes (state/clump_lanes.hpp).
  template <class Vector, class Inverse>
  static Vector velocity_in(const Vector& axis, const Vector& l, const Inverse& inv) noexcept {
    return rotation::angular_velocity(axis, l, inv);
  }
  /// L = I w.
  static vec3 momentum(const orientation& axis, const vec3& w,
                       const inverse_inertia& inv) noexcept {
    return w / inv.transverse + (1 / inv.axial - 1 / inv.transverse) * w.dot(axis) * axis;
  }
};

template <>
struct clump_traits<shape::clump> {
  using orientation = rotation::quaternion;
  using inverse_inertia = vec3;  // 1 / principal moments
  using offset = vec3;

  static std::vector<offset> offsets(const shape::clump& s) {
    return of_elements(s, [](const auto& e) { return e.centre; });
  }
  static std::vector<double> radii(const shape::clump& s) {
    return of_elements(s, [](const auto& e) { return e.radius; });
  }
  static inverse_inertia inverse(const shape::clump& s, double density) {
    return (density * s.principal_inertia()).cwiseInverse();
  }
  static double largest(const inverse_inertia& inv) { return inv.maxCoeff(); }
  /// The unit quaternion along q; throws for a zero or non-finite one.
  static orientation normalised(const std::string& where, const orientation& q) {
    const double length = q.norm();
    if (!std::isfinite(length) || !(length > 0))
      throw invalid_parameter(pebble::detail::concat(where, " orientation quaternion has norm ",
                                                     length, "; allowed range (0, inf), finite"));
    return q.normalized();
  }
  static vec3 place(const vec3& centre, const orientation& q, const offset& x) noexcept {
    return centre + q * x;
  }
  /// The rotation matrix: one conversion per body, then 9 multiplications per vector.
  using frame = mat3;
  static frame frame_of(const orientation& q) noexcept {
    rotation_of<double> r = rotation_from(q.w(), q.x(), q.y(), q.z());
    frame f;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) f(i, j) = r(i, j);
    return f;
  }
  /// A rotation matrix over doubles or lanes (state/clump_lanes.hpp).
  template <class T>
  struct rotation_of {
    T m[3][3];
    const T& operator()(int i, int j) const noexcept { return m[i][j]; }
  };
  /// The matrix of the unit quaternion (w, x, y, z) by the operations of Eigen's
  /// toRotationMatrix, in its order, so that the lanes and the scalar path agree to the bit.
  template <class T>
  static rotation_of<T> rotation_from(const T& w, const T& x, const T& y, const T& z) noexcept {
    T tx = 2.0 * x, ty = 2.0 * y, tz = 2.0 * z;
    T twx = tx * w, twy = ty * w, twz = tz * w;
    T txx = tx * x, txy = ty * x, txz = tz * x;
    T tyy = ty * y, tyz = tz * y, tzz = tz * z;
    return {{{1.0 - (tyy + tzz), txy - twz, txz + twy},
             {txy + twz, 1.0 - (txx + tzz), tyz - twx},
             {txz - twy, tyz + twx, 1.0 - (txx + tyy)}}};
  }
  static vec3 place_in(const vec3& centre, const frame& r, const offset& x) noexcept {
    return centre + r * x;
  }
  /// w = R diag(1/I) R^T L, written out in the order Eigen's products r^T l and r b sum in:
  /// through Eigen's expressions GCC 12 paired the components in vector registers assembled on
  /// the stack, whose loads then waited on the stores of their halves (the tri-sphere clumps'
  /// advance took 15 % longer; docs/benchmarks.md).
  /// Over doubles (Frame mat3, Vector vec3) or lanes (rotation_of and lane vectors).
  template <class Frame, class Vector>
  static Vector velocity_in(const Frame& r, const Vector& l, const Vector& inv) noexcept {
    // Aggregate locals not const: core/lanes.hpp, "Locals that are not const".
    auto b0 = inv.x() * ((r(0, 0) * l.x() + r(1, 0) * l.y()) + r(2, 0) * l.z());
    auto b1 = inv.y() * ((r(0, 1) * l.x() + r(1, 1) * l.y()) + r(2, 1) * l.z());
    auto b2 = inv.z() * ((r(0, 2) * l.x() + r(1, 2) * l.y()) + r(2, 2) * l.z());
    Vector w;
    w.x() = (r(0, 0) * b0 + r(0, 1) * b1) + r(0, 2) * b2;
    w.y() = (r(1, 0) * b0 + r(1, 1) * b1) + r(1, 2) * b2;
    w.z() = (r(2, 0) * b0 + r(2, 1) * b1) + r(2, 2) * b2;
    return w;
  }
  static vec3 momentum(const orientation& q, const vec3& w, const inverse_inertia& inv) noexcept {
    return q * (q.conjugate() * w).cwiseQuotient(inv);
  }
};

}  // namespace pebble::state
