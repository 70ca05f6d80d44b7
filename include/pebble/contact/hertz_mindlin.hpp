#pragma once
// Hertz-Mindlin no-slip contact with restitution damping, as EDEM and LIGGGHTS define it
// (Hertz 1882; Mindlin 1949; damping of Tsuji et al. 1992 in the form of Antypov & Elliott 2011).
// docs/physics/contact.md states the formulas, units and caveats.
#include <pebble/contact/detail/tangential.hpp>
#include <pebble/contact/geometry.hpp>
#include <pebble/core/pair_coefficients.hpp>

#include <algorithm>
#include <cmath>
#include <string_view>

namespace pebble::contact {

struct hertz_mindlin {
  using history_type = tangential_spring;
  static constexpr std::string_view name = "hertz_mindlin";

  void validate() const noexcept {}  // no parameters beyond the pair's

  /// F_n = 4/3 E* sqrt(R*) delta^(3/2) - 2 sqrt(5/6) beta sqrt(S_n m*) v_n, clamped at 0;
  /// F_t = -S_t xi + 2 sqrt(5/6) beta sqrt(S_t m*) v_t, capped at mu_s F_n;
  /// S_n = 2 E* sqrt(R* delta), S_t = 8 G* sqrt(R* delta).
  force evaluate(const geometry& g, const pair_coefficients& p, history_type& spring,
                 double dt) const noexcept {
    const double contact_radius = std::sqrt(g.effective_radius * g.overlap);  // a = sqrt(R* delta)
    const double normal_stiffness = 2 * p.effective_young * contact_radius;
    const double tangential_stiffness = 8 * p.effective_shear * contact_radius;
    const double damping_factor = -2 * sqrt_five_sixths * p.damping_ratio;  // >= 0
    const double elastic = 2.0 / 3.0 * normal_stiffness * g.overlap;
    const double normal_root = std::sqrt(normal_stiffness * g.effective_mass);
    const double normal = std::max(0.0, elastic + damping_factor * normal_root * g.normal_speed);
    // sqrt(k_t m*) = sqrt(k_n m*) sqrt(4 G*/E*): one square root fewer per contact.
    const vec3 tangential_damping =
        -damping_factor * (2 * p.shear_young_root * normal_root) * g.tangential_velocity;
    const vec3 tangential = detail::spring_force(spring, g, tangential_stiffness,
                                                 tangential_damping, p.friction * normal, dt);
    return {normal, elastic, tangential};
  }

  /// Elastic energy of the normal spring, 8/15 E* sqrt(R*) delta^(5/2) [J].
  double normal_energy(const geometry& g, const pair_coefficients& p) const noexcept {
    return 8.0 / 15.0 * p.effective_young * std::sqrt(g.effective_radius) *
           std::pow(g.overlap, 2.5);
  }

  /// Energy held by the tangential spring at the current stiffness, S_t |xi|^2 / 2 [J].
  double tangential_energy(const geometry& g, const pair_coefficients& p,
                           const history_type& spring) const noexcept {
    const double stiffness = 8 * p.effective_shear * std::sqrt(g.effective_radius * g.overlap);
    return 0.5 * stiffness * spring.displacement.squaredNorm();
  }

 private:
  static constexpr double sqrt_five_sixths = 0.91287092917527685576;  // sqrt(5/6)
};

}  // namespace pebble::contact
