#pragma once
// Viscous rolling resistance (Ai, Chen, Rotter & Ooi 2011, model type B):
//   tau_i = -mu_r F_n R* (R* w_rt),  tau_j = -tau_i,  mu_r in s/m.
// The torque grows with the rolling velocity R* |w_rt| and vanishes at rest: it never chatters
// and cannot hold a heap by itself. docs/physics/rolling.md.
#include <pebble/rolling/geometry.hpp>

#include <string_view>

namespace pebble::rolling {

struct viscous {
  using history_type = no_history;
  static constexpr bool active = true;
  static constexpr std::string_view name = "viscous";
  void validate() const noexcept {}

  /// Per material pair: mu_r of the pair parameters. A length has no meaning here (the torque
  /// grows with speed), so rolling_friction_length is refused.
  using coefficients = friction_coefficients;
  coefficients derive(const resolved_material& a, const resolved_material& b,
                      const pair_parameters& p) const {
    if (p.rolling_friction_length > 0)
      throw invalid_parameter(pebble::detail::concat(
          "rolling::viscous: rolling_friction_length = ", p.rolling_friction_length,
          " m; this model takes rolling_friction in s/m only (allowed length: 0)"));
    return friction_coefficients::of(a, b, p);
  }

  template <class T>
  basic_torque<T> evaluate(const basic_geometry<T>& g, const coefficients& c,
                           history_type&) const noexcept {
    const vec3_of<T> on_i = -c.rolling_friction * g.normal_force * g.effective_radius *
                            g.effective_radius * relative_rolling_velocity(g);
    return {on_i, -on_i};
  }
};

}  // namespace pebble::rolling
