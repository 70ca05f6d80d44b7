#pragma once
// The sphere shape: one element, no orientation, scalar inertia.
#include <pebble/core/error.hpp>

#include <numbers>
#include <string_view>

namespace pebble::shape {

/// A solid sphere; the value passed to simulation::add.
struct sphere {
  double radius = 0;  ///< m, in (0, inf)

  static constexpr std::string_view name = "sphere";
  /// One element per body: bodies and elements share indices and arrays.
  static constexpr bool single_element = true;

  void validate(std::string_view where) const {
    pebble::detail::require_positive(pebble::detail::concat(where, " sphere.radius"), radius);
  }
  /// 4/3 pi R^3 [m^3]
  double volume() const noexcept { return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius; }
  /// m = rho 4/3 pi R^3 [kg], multiplied in this order (the benchmark baseline's)
  double mass(double density) const noexcept {
    return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  }
  double bounding_radius() const noexcept { return radius; }
  /// I = 2/5 m R^2 [kg m^2]
  double moment_of_inertia(double density) const noexcept {
    return 0.4 * mass(density) * radius * radius;
  }
};

}  // namespace pebble::shape
