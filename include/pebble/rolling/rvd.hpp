#pragma once
// EDEM's "rolling resistance, constant directional torque" (RVD; Santos et al., eq. 3):
//   tau_i = tau_j = -mu_r F_n R* u,  u = unit tangential part of (w_i + w_j),  mu_r dimensionless
//   (or a length eta in place of mu_r R*).
// For a wall contact u is the unit tangential part of w_i. Both bodies receive the same torque,
// so it dissipates but does not conserve angular momentum. docs/physics/rolling.md.
#include <pebble/rolling/geometry.hpp>

#include <string_view>

namespace pebble::rolling {

struct rvd {
  using history_type = no_history;
  static constexpr bool active = true;
  static constexpr std::string_view name = "rvd";
  static constexpr bool conserves_angular_momentum = false;  ///< both bodies get the same torque
  void validate() const noexcept {}

  /// Per material pair: mu_r of the pair parameters.
  using coefficients = friction_coefficients;
  coefficients derive(const resolved_material& a, const resolved_material& b,
                      const pair_parameters& p) const noexcept {
    return friction_coefficients::of(a, b, p);
  }

  torque evaluate(const geometry& g, const coefficients& c, history_type&) const noexcept {
    const vec3 spin = tangential_part(g.angular_velocity_i + g.angular_velocity_j, g.normal);
    const double speed = spin.norm();
    if (speed == 0) return {};
    const vec3 t = -c.lever(g.effective_radius) * g.normal_force / speed * spin;
    return {t, t};
  }
};

}  // namespace pebble::rolling
