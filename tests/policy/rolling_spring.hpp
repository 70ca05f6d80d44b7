#pragma once
// The rolling model of docs/adding-a-policy.md, verbatim: a rolling model with a stiffness and a
// per-contact history of its own, written against the public headers only.
#include <pebble/core/effective_moduli.hpp>
#include <pebble/rolling/geometry.hpp>

#include <algorithm>
#include <string_view>

namespace pebble::rolling {

/// An elastic-plastic rolling spring: the relative rolling rotation theta accumulates, the
/// torque is -k_r theta with k_r = stiffness_ratio E* R*^3, capped at mu_r R* F_n.
struct spring {
  double stiffness_ratio = 0.1;  ///< k_r / (E* R*^3), dimensionless

  struct history_type {
    vec3 rotation = vec3::Zero();                     ///< theta [rad]
    void mirror() noexcept { rotation = -rotation; }  ///< j's view turns the other way
  };
  static constexpr bool active = true;
  static constexpr std::string_view name = "spring";
  void validate() const {
    pebble::detail::require_positive("rolling::spring.stiffness_ratio", stiffness_ratio);
  }

  /// Per material pair: E* scaled by the ratio, and mu_r.
  struct coefficients {
    double modulus;           ///< k_r / R*^3 [Pa]
    double rolling_friction;  ///< mu_r, dimensionless
  };
  coefficients derive(const resolved_material& a, const resolved_material& b,
                      const pair_parameters& p) const {
    return {stiffness_ratio * effective_young(a, b), p.rolling_friction};
  }

  torque evaluate(const geometry& g, const coefficients& c, history_type& h) const noexcept {
    h.rotation = tangential_part(h.rotation, g.normal) + g.history_step * relative_rolling_drift(g);
    const double r = g.effective_radius, stiffness = c.modulus * r * r * r;
    vec3 on_i = -stiffness * h.rotation;
    const double limit = c.rolling_friction * r * g.normal_force;
    if (on_i.squaredNorm() > limit * limit) {
      on_i *= limit / on_i.norm();
      h.rotation = on_i / -stiffness;  // the spring holds the capped torque
    }
    return {on_i, -on_i};
  }
};

}  // namespace pebble::rolling
