#pragma once
// Directional constant torque (Ai, Chen, Rotter & Ooi 2011, model type A):
//   tau_i = -mu_r R* F_n w_rt / |w_rt|,  tau_j = -tau_i,  mu_r dimensionless (or a length eta
//   in place of mu_r R*).
// Its magnitude does not depend on speed, so near rest the plain form reverses w_rt every step
// (chatter). The bounded form, the default, limits the magnitude so that it cannot reverse w_rt
// within one step, |tau| <= |w_rt| / (2 dt k), k = 2 max(z_i / I_i, z_j / I_j) (z_i / I_i at a
// wall), z a body's contacts, so that the bounds of all a body's contacts together cannot
// either (for one contact between equal bodies k = 1/I_i + 1/I_j). Near rest it then acts like
// a viscous torque, so a body held on a slope creeps at a speed proportional to dt.
// docs/physics/rolling.md.
#include <pebble/rolling/geometry.hpp>

#include <string_view>

namespace pebble::rolling {

struct constant_torque {
  bool bounded = true;  ///< limit the torque so that it cannot reverse w_rt within one step

  using history_type = no_history;
  static constexpr bool active = true;
  /// The bound reads geometry::shared_inverse_inertia.
  static constexpr bool uses_contact_counts = true;
  static constexpr std::string_view name = "constant_torque";
  void validate() const noexcept {}

  /// Per material pair: mu_r of the pair parameters.
  using coefficients = friction_coefficients;
  coefficients derive(const resolved_material& a, const resolved_material& b,
                      const pair_parameters& p) const noexcept {
    return friction_coefficients::of(a, b, p);
  }

  template <class T>
  basic_torque<T> evaluate(const basic_geometry<T>& g, const coefficients& c,
                           history_type&) const noexcept {
    vec3_of<T> w_rt = relative_rolling_velocity(g);  // not const: core/lanes.hpp
    const T speed = w_rt.norm();
    const auto still = speed == 0.0;
    if (lane::all(still)) return {};
    const T per_speed = opposing_torque_per_speed(T(c.lever(g.effective_radius) * g.normal_force),
                                                  speed, g, bounded);
    vec3_of<T> on_i = lane::choose(still, vec3_of<T>::Zero(), vec3_of<T>(-per_speed * w_rt));
    return {on_i, -on_i};
  }
};

}  // namespace pebble::rolling
