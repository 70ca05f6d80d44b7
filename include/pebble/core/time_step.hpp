#pragma once
// Time-step estimates: the Rayleigh time of an element sphere and the duration of an undamped
// Hertz impact (Johnson, Contact Mechanics, 1985, sec. 11.1; docs/physics/time_step.md).
#include <pebble/core/materials.hpp>

#include <cmath>
#include <numbers>

namespace pebble {

/// T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766): the period of the Rayleigh surface wave
/// across a sphere of radius R [s].
inline double rayleigh_time(const resolved_material& m, double radius) noexcept {
  return std::numbers::pi * radius * std::sqrt(m.density / m.shear_modulus) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

struct hertz_impact {
  double max_overlap;   ///< m
  double max_force;     ///< N
  double contact_time;  ///< s
};

/// Undamped Hertz impact at approach speed v of bodies with effective modulus E*, radius R* and
/// mass m*.
inline hertz_impact undamped_hertz_impact(double effective_young, double effective_radius,
                                          double effective_mass, double speed) noexcept {
  const double stiffness = 4.0 / 3.0 * effective_young * std::sqrt(effective_radius);
  const double max_overlap = std::pow(
      15 * effective_mass * speed * speed / (16 * effective_young * std::sqrt(effective_radius)),
      0.4);
  return {max_overlap, stiffness * std::pow(max_overlap, 1.5), 2.943275 * max_overlap / speed};
}

}  // namespace pebble
