#pragma once
// Hertz-Mindlin no-slip contact with restitution damping, as EDEM and LIGGGHTS define it
// (Hertz 1882; Mindlin 1949; damping of Tsuji et al. 1992 in the form of Antypov & Elliott 2011),
// with the normal damping chosen so that the requested restitution is the achieved one.
// docs/physics/contact.md states the formulas, units and caveats.
#include <pebble/contact/detail/tangential.hpp>
#include <pebble/contact/geometry.hpp>
#include <pebble/contact/restitution.hpp>
#include <pebble/core/effective_moduli.hpp>
#include <pebble/core/materials.hpp>

#include <cmath>
#include <string_view>

namespace pebble::contact {

struct hertz_mindlin {
  /// How the normal dashpot follows from the restitution (default: achieved as requested).
  damping_rule damping = damping_rule::achieved_restitution;
  /// The tangential dashpot of EDEM and LIGGGHTS (-2 sqrt(5/6) beta sqrt(S_t m*)); false drops it,
  /// as studies that neglect tangential damping (the cyclic oedometer study) set it.
  bool tangential_dashpot = true;

  using history_type = tangential_spring;
  static constexpr std::string_view name = "hertz_mindlin";

  /// Per material pair, computed once.
  struct coefficients {
    double effective_young = 0;     ///< E* [Pa]
    double effective_shear = 0;     ///< G* [Pa]
    double shear_young_root = 0;    ///< sqrt(G*/E*): the tangential damping from the normal one
    double normal_damping = 0;      ///< c_n / sqrt(S_n m*), >= 0
    double tangential_damping = 0;  ///< c_t / sqrt(S_t m*) = -2 sqrt(5/6) beta(e), >= 0
    double friction = 0;            ///< mu_s
    bool plastic = false;           ///< e = 0 with achieved_restitution
  };

  void validate() const { require_damping_rule("contact::hertz_mindlin.damping", damping); }

  coefficients derive(const resolved_material& a, const resolved_material& b,
                      const pair_parameters& p) const {
    coefficients c;
    c.effective_young = effective_young(a, b);
    c.effective_shear = effective_shear(a, b);
    c.shear_young_root = std::sqrt(c.effective_shear / c.effective_young);
    const double edem = -2 * sqrt_five_sixths * edem_damping_ratio(p.restitution);
    c.tangential_damping = tangential_dashpot ? edem : 0;
    c.friction = p.friction;
    if (damping == damping_rule::edem_formula) {
      c.normal_damping = edem;
    } else if (p.restitution == 0) {
      c.plastic = true;
    } else {
      // The dimensionless gamma multiplies sqrt(k_h m*) delta^(1/4) with k_h = 4/3 E* sqrt(R*),
      // and sqrt(S_n m*) = sqrt(3/2) sqrt(k_h m*) delta^(1/4).
      c.normal_damping = damping_for_restitution(hertz_form, p.restitution) / sqrt_three_halves;
    }
    return c;
  }

  /// F_n = max(0, 4/3 E* sqrt(R*) delta^(3/2) + c_n v_n), c_n = normal_damping sqrt(S_n m*)
  /// (fully plastic: c_n = m* / (2 dt));
  /// F_t = -S_t xi - tangential_damping sqrt(S_t m*) v_t, capped at mu_s F_n;
  /// S_n = 2 E* sqrt(R* delta), S_t = 8 G* sqrt(R* delta); dt is the time step.
  template <class T>
  basic_force<T> evaluate(const basic_geometry<T>& g, const coefficients& c,
                          basic_tangential_spring<T>& spring, double dt) const noexcept {
    const T contact_radius = lane::sqrt(g.effective_radius * g.overlap);  // a = sqrt(R* delta)
    const T normal_stiffness = 2 * c.effective_young * contact_radius;
    const T tangential_stiffness = 8 * c.effective_shear * contact_radius;
    T elastic = 2.0 / 3.0 * normal_stiffness * g.overlap;  // not const: core/lanes.hpp
    const T normal_root = lane::sqrt(normal_stiffness * g.effective_mass);
    const T normal_dashpot =
        c.plastic ? T(g.effective_mass * (0.5 / dt)) : T(c.normal_damping * normal_root);
    T normal = lane::max(T(0.0), elastic + normal_dashpot * g.normal_speed);
    // sqrt(S_t m*) = sqrt(S_n m*) sqrt(4 G*/E*): one square root fewer per contact.
    vec3_of<T> tangential_viscous =
        -c.tangential_damping * (2 * c.shear_young_root * normal_root) * g.tangential_velocity;
    vec3_of<T> tangential = detail::spring_force<T>(spring, g, tangential_stiffness,
                                                    tangential_viscous, T(c.friction * normal));
    return {normal, elastic, tangential};
  }

  /// Elastic energy of the normal spring, 8/15 E* sqrt(R*) delta^(5/2) [J].
  double normal_energy(const geometry& g, const coefficients& c) const noexcept {
    return 8.0 / 15.0 * c.effective_young * std::sqrt(g.effective_radius) *
           std::pow(g.overlap, 2.5);
  }

  /// Energy held by the tangential spring at the current stiffness, S_t |xi|^2 / 2 [J].
  double tangential_energy(const geometry& g, const coefficients& c,
                           const history_type& spring) const noexcept {
    const double stiffness = 8 * c.effective_shear * std::sqrt(g.effective_radius * g.overlap);
    return 0.5 * stiffness * spring.displacement.squaredNorm();
  }

 private:
  static constexpr double sqrt_five_sixths = 0.91287092917527685576;   // sqrt(5/6)
  static constexpr double sqrt_three_halves = 1.22474487139158904910;  // sqrt(3/2)
};

}  // namespace pebble::contact
