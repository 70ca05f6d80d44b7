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

  template <class T>
  basic_torque<T> evaluate(const basic_geometry<T>& g, const coefficients& c,
                           history_type&) const noexcept {
    return {resisting(c, g.angular_velocity_i, g.arm_length_i, g.normal_force),
            resisting(c, g.angular_velocity_j, g.arm_length_j, g.normal_force)};
  }

 private:
  /// -mu_r l F_n w / |w| for one body: zero while it does not spin, and for a wall (l = 0).
  template <class T>
  static vec3_of<T> resisting(const coefficients& c, const vec3_of<T>& w, const T& arm,
                              const T& normal_force) noexcept {
    const T speed = w.norm();
    const auto acts = speed > 0.0 && arm > 0.0;
    if (!lane::any(acts)) return vec3_of<T>::Zero();
    const vec3_of<T> t = -(c.lever(arm) * normal_force / speed) * w;
    return lane::choose(acts, t, vec3_of<T>::Zero());
  }
};

}  // namespace pebble::rolling
