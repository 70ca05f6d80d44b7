#pragma once
// EDEM's standard rolling friction (the "rolling friction" of its Hertz-Mindlin model; Ai et
// al. 2011 class the family as type A):
//   tau_i = -mu_r F_n R_i w_i / |w_i|,   tau_j = -mu_r F_n R_j w_j / |w_j|,
// R the distance from a body's centre of mass to the contact point, w the body's own angular
// velocity: each body's torque opposes its own spin, not the pair's relative rolling, so two
// bodies turning together as one (a rigid rotation of the bed in a drum) are slowed too, and
// counter-rotating ones (rolling over each other without relative rolling of their surfaces)
// both. A wall receives nothing. mu_r dimensionless, or a length (pair_parameters
// rolling_friction_length) replacing mu_r R. docs/physics/rolling.md.
#include <pebble/rolling/geometry.hpp>

#include <string_view>

namespace pebble::rolling {

struct edem_standard {
  using history_type = no_history;
  static constexpr bool active = true;
  /// The contact loop fills geometry::arm_length_i and _j for this model only.
  static constexpr bool uses_arm_lengths = true;
  static constexpr std::string_view name = "edem_standard";
  static constexpr bool conserves_angular_momentum = false;  ///< each body resists its own spin
  void validate() const noexcept {}

  using coefficients = friction_coefficients;
  coefficients derive(const resolved_material& a, const resolved_material& b,
                      const pair_parameters& p) const noexcept {
    return friction_coefficients::of(a, b, p);
  }

  torque evaluate(const geometry& g, const coefficients& c, history_type&) const noexcept {
    torque t;
    const double wi = g.angular_velocity_i.norm();
    if (wi > 0) t.on_i = -(c.lever(g.arm_length_i) * g.normal_force / wi) * g.angular_velocity_i;
    if (g.arm_length_j > 0) {  // zero for a wall
      const double wj = g.angular_velocity_j.norm();
      if (wj > 0) t.on_j = -(c.lever(g.arm_length_j) * g.normal_force / wj) * g.angular_velocity_j;
    }
    return t;
  }
};

}  // namespace pebble::rolling
