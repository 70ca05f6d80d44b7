#pragma once
// Linear spring-dashpot contact (Cundall & Strack 1979) with restitution damping and a
// tangential spring capped by Coulomb friction. docs/physics/contact.md states the formulas,
// units and caveats.
#include <pebble/contact/detail/tangential.hpp>
#include <pebble/contact/geometry.hpp>
#include <pebble/core/error.hpp>
#include <pebble/core/pair_coefficients.hpp>

#include <algorithm>
#include <cmath>
#include <string_view>

namespace pebble::contact {

/// Give either normal_stiffness (one k_n for every pair) or design_speed (k_n per contact from
/// the materials, so that an impact at that speed has the Hertz peak overlap).
struct hookean {
  double normal_stiffness = 0;                    ///< k_n [N/m], or 0 to use design_speed
  double design_speed = 0;                        ///< V [m/s], or 0 to use normal_stiffness
  double tangential_stiffness_ratio = 2.0 / 7.0;  ///< k_t / k_n; 2/7 equalises the normal and
                                                  ///< tangential periods of solid spheres

  /// Per contact: the tangential spring, and k_n once derived from design_speed. k_n depends
  /// only on the two bodies (R*, m*, E*), so it is computed at first touch rather than with a
  /// pow() every step.
  struct history_type {
    tangential_spring spring;
    double normal_stiffness = 0;

    void mirror() noexcept { spring.mirror(); }  // k_n is symmetric in i and j
  };
  static constexpr std::string_view name = "hookean";

  void validate() const {
    const bool one_set = (normal_stiffness > 0) != (design_speed > 0);
    if (!one_set || !(normal_stiffness >= 0) || !(design_speed >= 0) ||
        !std::isfinite(normal_stiffness + design_speed))
      throw invalid_parameter(pebble::detail::concat(
          "contact::hookean: normal_stiffness = ", normal_stiffness,
          ", design_speed = ", design_speed, "; exactly one must be set, in (0, inf)"));
    pebble::detail::require_positive("contact::hookean.tangential_stiffness_ratio",
                                     tangential_stiffness_ratio);
  }

  /// k_n, either given or 16/15 sqrt(R*) E* (15 m* V^2 / (16 sqrt(R*) E*))^(1/5).
  double stiffness(const geometry& g, const pair_coefficients& p) const noexcept {
    if (normal_stiffness > 0) return normal_stiffness;
    const double hertz = std::sqrt(g.effective_radius) * p.effective_young;
    return 16.0 / 15.0 * hertz *
           std::pow(15 * g.effective_mass * design_speed * design_speed / (16 * hertz), 0.2);
  }

  /// F_n = k_n delta + gamma_n v_n, clamped at 0; F_t = -k_t xi - gamma_t v_t, capped at
  /// mu_s F_n; gamma = 2 sqrt(m* k) (-ln e) / sqrt(ln^2 e + pi^2) = -2 beta sqrt(m* k).
  force evaluate(const geometry& g, const pair_coefficients& p, history_type& history,
                 double dt) const noexcept {
    if (history.normal_stiffness == 0) history.normal_stiffness = stiffness(g, p);
    const double kn = history.normal_stiffness;
    const double kt = tangential_stiffness_ratio * kn;
    const double damping_factor = -2 * p.damping_ratio;  // >= 0
    const double elastic = kn * g.overlap;
    const double normal =
        std::max(0.0, elastic + damping_factor * std::sqrt(g.effective_mass * kn) * g.normal_speed);
    const vec3 tangential_damping =
        -damping_factor * std::sqrt(g.effective_mass * kt) * g.tangential_velocity;
    const vec3 tangential =
        detail::spring_force(history.spring, g, kt, tangential_damping, p.friction * normal, dt);
    return {normal, elastic, tangential};
  }

  double normal_energy(const geometry& g, const pair_coefficients& p) const noexcept {
    return 0.5 * stiffness(g, p) * g.overlap * g.overlap;
  }

  double tangential_energy(const geometry& g, const pair_coefficients& p,
                           const history_type& history) const noexcept {
    return 0.5 * tangential_stiffness_ratio * stiffness(g, p) *
           history.spring.displacement.squaredNorm();
  }
};

}  // namespace pebble::contact
