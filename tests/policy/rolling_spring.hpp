#pragma once
// The rolling model of docs/adding-a-policy.md, verbatim: a rolling model with a stiffness and a
// per-contact history of its own, written against the public headers only.
#include <pebble/core/effective_moduli.hpp>
#include <pebble/rolling/geometry.hpp>

#include <string_view>

namespace pebble::rolling {

/// An elastic-plastic rolling spring: the relative rolling rotation theta accumulates, the
/// torque is -k_r theta with k_r = stiffness_ratio E* R*^3, capped at mu_r R* F_n.
struct spring {
  double stiffness_ratio = 0.1;  ///< k_r / (E* R*^3), dimensionless

  /// Written over its number type, as every per-contact state is, so that the model also
  /// runs with one contact per lane (core/lanes.hpp).
  template <class T>
  struct rotation_history {
    vec3_of<T> rotation = vec3_of<T>::Zero();         ///< theta [rad]
    void mirror() noexcept { rotation = -rotation; }  ///< j's view turns the other way
  };
  using history_type = rotation_history<double>;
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

  /// Branches are lane-wise choices (lane::choose), which for one contact are the plain
  /// branches.
  template <class T>
  basic_torque<T> evaluate(const basic_geometry<T>& g, const coefficients& c,
                           rotation_history<T>& h) const noexcept {
    h.rotation = tangential_part(h.rotation, g.normal) + g.history_step * relative_rolling_drift(g);
    const T r = g.effective_radius, stiffness = c.modulus * r * r * r;
    vec3_of<T> on_i = -stiffness * h.rotation;
    const T limit = c.rolling_friction * r * g.normal_force;
    const auto capped = on_i.squaredNorm() > limit * limit;
    if (lane::any(capped)) {
      on_i = lane::choose(capped, vec3_of<T>(on_i * (limit / on_i.norm())), on_i);
      // The spring holds the capped torque.
      h.rotation = lane::choose(capped, vec3_of<T>(on_i / -stiffness), h.rotation);
    }
    return {on_i, -on_i};
  }
};

}  // namespace pebble::rolling
