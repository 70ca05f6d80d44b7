#pragma once
// EDEM's "rolling resistance, constant directional torque" (RVD; Santos et al., eq. 3):
//   tau_i = tau_j = -mu_r F_n R* u,  u = unit tangential part of (w_i + w_j),  mu_r dimensionless
//   (or a length eta in place of mu_r R*).
// For a wall contact u is the unit tangential part of w_i. Both bodies receive the same torque,
// so it dissipates but does not conserve angular momentum. Its magnitude does not depend on speed,
// so near rest the plain form reverses the spin every step (chatter), as the plain constant torque
// does. The bounded form, the default, limits it as constant_torque does: |tau| <= |spin| / (2 dt
// k), k = 2 max(z_i / I_i, z_j / I_j) (z_i / I_i at a wall), z a body's contacts: for one
// contact between equal bodies, k = 1/I_i + 1/I_j is the rate at which tau changes w_i + w_j,
// and the bound half the torque that stops the spin in a step; shared by z contacts, their sum
// cannot reverse a body's spin either. docs/physics/rolling.md.
#include <pebble/rolling/geometry.hpp>

#include <string_view>

namespace pebble::rolling {

struct rvd {
  bool bounded = true;  ///< limit the torque so that it cannot reverse the spin within one step

  using history_type = no_history;
  static constexpr bool active = true;
  /// The bound reads geometry::shared_inverse_inertia.
  static constexpr bool uses_contact_counts = true;
  static constexpr std::string_view name = "rvd";
  static constexpr bool conserves_angular_momentum = false;  ///< both bodies get the same torque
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
    const vec3_of<T> spin =
        tangential_part(vec3_of<T>(g.angular_velocity_i + g.angular_velocity_j), g.normal);
    const T speed = spin.norm();
    const auto still = speed == 0.0;
    if (lane::all(still)) return {};
    const T per_speed = opposing_torque_per_speed(T(c.lever(g.effective_radius) * g.normal_force),
                                                  speed, g, bounded);
    const vec3_of<T> t = lane::choose(still, vec3_of<T>::Zero(), vec3_of<T>(-per_speed * spin));
    return {t, t};
  }
};

}  // namespace pebble::rolling
