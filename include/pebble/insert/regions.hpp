#pragma once
// Regions that particles are inserted into (insert/fill.hpp, insert/lattice.hpp) and measured in
// (observe/): a box and a cylinder, each able to say whether a sphere lies wholly inside, to
// draw a uniformly distributed point, and to give its volume and its bounding box. Walls inside or
// around a region are respected by the fill itself, so a region may be the plain box around a
// vessel.
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/insert/random_stream.hpp>
#include <pebble/wall/direction.hpp>

#include <cmath>
#include <string_view>

namespace pebble::insert {

/// The axis-aligned box [low, high] [m].
struct box_region {
  vec3 low = vec3::Zero(), high = vec3::Zero();

  void prepare(std::string_view where) const {
    pebble::detail::require_finite_vector(pebble::detail::concat(where, ": low"), low);
    pebble::detail::require_finite_vector(pebble::detail::concat(where, ": high"), high);
    for (int k = 0; k < 3; ++k)
      if (!(high[k] > low[k]))
        throw invalid_parameter(pebble::detail::concat(where, ": high[", k, "] = ", high[k],
                                                       "; allowed range (low[", k, "] = ", low[k],
                                                       ", inf): the box has no volume"));
  }
  double volume() const noexcept { return (high - low).prod(); }
  /// Whether the sphere of radius r at x lies wholly inside.
  bool holds(const vec3& x, double r) const noexcept {
    return ((x.array() - r) >= low.array()).all() && ((x.array() + r) <= high.array()).all();
  }
  vec3 draw(random_stream& random) const noexcept {
    return {random.uniform(low.x(), high.x()), random.uniform(low.y(), high.y()),
            random.uniform(low.z(), high.z())};
  }
  box_region bounding_box() const noexcept { return *this; }
};

/// The solid cylinder of `radius` about the segment from `base` along `axis` for `length` [m].
struct cylinder_region {
  vec3 base = vec3::Zero();
  vec3 axis = vec3::UnitZ();  ///< normalised by prepare
  double radius = 0, length = 0;

  void prepare(std::string_view where) {
    pebble::detail::require_finite_vector(pebble::detail::concat(where, ": base"), base);
    axis = wall::detail::unit_direction(pebble::detail::concat(where, ": axis"), axis);
    pebble::detail::require_positive(pebble::detail::concat(where, ": radius"), radius);
    pebble::detail::require_positive(pebble::detail::concat(where, ": length"), length);
  }
  double volume() const noexcept { return 3.14159265358979323846 * radius * radius * length; }
  bool holds(const vec3& x, double r) const noexcept {
    const vec3 offset = x - base;
    const double along = offset.dot(axis);
    return along >= r && along <= length - r && (offset - along * axis).norm() <= radius - r;
  }
  /// Uniform in the volume: the radius as the square root of a uniform (area grows as rho^2).
  vec3 draw(random_stream& random) const noexcept {
    const vec3 u = wall::detail::any_perpendicular(axis), v = axis.cross(u);
    const double rho = radius * std::sqrt(random.uniform());
    const double phi = 2 * 3.14159265358979323846 * random.uniform();
    return base + random.uniform(0, length) * axis + rho * (std::cos(phi) * u + std::sin(phi) * v);
  }
  /// The smallest axis-aligned box holding it: the end discs' extents, radius sqrt(1 - a_k^2)
  /// along each coordinate k.
  box_region bounding_box() const noexcept {
    const vec3 end = base + length * axis;
    const vec3 reach = radius * (vec3::Ones() - axis.cwiseProduct(axis)).cwiseMax(0).cwiseSqrt();
    return {base.cwiseMin(end) - reach, base.cwiseMax(end) + reach};
  }
};

}  // namespace pebble::insert
