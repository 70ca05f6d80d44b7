#pragma once
// Linear spring-dashpot contact (Cundall & Strack 1979) with restitution damping (the requested
// restitution is the achieved one) and a tangential spring capped by Coulomb friction.
// docs/physics/contact.md states the formulas, units and caveats.
#include <pebble/contact/detail/tangential.hpp>
#include <pebble/contact/geometry.hpp>
#include <pebble/contact/restitution.hpp>
#include <pebble/core/effective_moduli.hpp>
#include <pebble/core/error.hpp>
#include <pebble/core/materials.hpp>

#include <cmath>
#include <string_view>

namespace pebble::contact {

/// Per contact of contact::hookean: the tangential spring, and k_n once derived from
/// design_speed. k_n depends only on the two bodies (R*, m*, E*), so it is computed at first
/// touch rather than with a pow() every step.
template <class T>
struct hookean_history {
  basic_tangential_spring<T> spring;
  T normal_stiffness = T(0.0);

  void mirror() noexcept { spring.mirror(); }  // k_n is symmetric in i and j
};

/// Give either normal_stiffness (one k_n for every pair) or design_speed (k_n per contact from
/// the materials, so that an impact at that speed has the Hertz peak overlap).
struct hookean {
  double normal_stiffness = 0;                    ///< k_n [N/m], or 0 to use design_speed
  double design_speed = 0;                        ///< V [m/s], or 0 to use normal_stiffness
  double tangential_stiffness_ratio = 2.0 / 7.0;  ///< k_t / k_n; 2/7 equalises the normal and
                                                  ///< tangential periods of solid spheres
  /// How the normal dashpot follows from the restitution (default: achieved as requested).
  damping_rule damping = damping_rule::achieved_restitution;

  using history_type = hookean_history<double>;
  static constexpr std::string_view name = "hookean";

  /// Per material pair, computed once.
  struct coefficients {
    double effective_young = 0;     ///< E* [Pa], for design_speed
    double normal_damping = 0;      ///< c_n / sqrt(m* k_n) = 2 zeta, >= 0
    double tangential_damping = 0;  ///< c_t / sqrt(m* k_t) = -2 beta(e), >= 0
    double friction = 0;            ///< mu_s
    bool plastic = false;           ///< e = 0 with achieved_restitution
  };

  void validate() const {
    const bool one_set = (normal_stiffness > 0) != (design_speed > 0);
    if (!one_set || !(normal_stiffness >= 0) || !(design_speed >= 0) ||
        !std::isfinite(normal_stiffness + design_speed))
      throw invalid_parameter(pebble::detail::concat(
          "contact::hookean: normal_stiffness = ", normal_stiffness,
          ", design_speed = ", design_speed, "; exactly one must be set, in (0, inf)"));
    pebble::detail::require_positive("contact::hookean.tangential_stiffness_ratio",
                                     tangential_stiffness_ratio);
    require_damping_rule("contact::hookean.damping", damping);
  }

  coefficients derive(const resolved_material& a, const resolved_material& b,
                      const pair_parameters& p) const {
    coefficients c;
    c.effective_young = effective_young(a, b);
    c.tangential_damping = -2 * edem_damping_ratio(p.restitution);
    c.friction = p.friction;
    if (damping == damping_rule::edem_formula)
      c.normal_damping = c.tangential_damping;
    else if (p.restitution == 0)
      c.plastic = true;
    else
      c.normal_damping = damping_for_restitution(linear_form, p.restitution);
    return c;
  }

  /// k_n, either given or 16/15 sqrt(R*) E* (15 m* V^2 / (16 sqrt(R*) E*))^(1/5).
  template <class T>
  T stiffness(const basic_geometry<T>& g, const coefficients& c) const noexcept {
    if (normal_stiffness > 0) return T(normal_stiffness);
    const T hertz = lane::sqrt(g.effective_radius) * c.effective_young;
    const T ratio = 15.0 * g.effective_mass * design_speed * design_speed / (16.0 * hertz);
    return 16.0 / 15.0 * hertz * lane::each(ratio, [](double x) { return std::pow(x, 0.2); });
  }

  /// F_n = max(0, k_n delta + c_n v_n), c_n = normal_damping sqrt(m* k_n) (fully plastic:
  /// c_n = m* / (2 dt)); F_t = -k_t xi - tangential_damping sqrt(m* k_t) v_t, capped at
  /// mu_s F_n; dt is the time step.
  template <class T>
  basic_force<T> evaluate(const basic_geometry<T>& g, const coefficients& c,
                          hookean_history<T>& history, double dt) const noexcept {
    const auto fresh = history.normal_stiffness == 0.0;
    if (lane::any(fresh))
      history.normal_stiffness = lane::choose(fresh, stiffness<T>(g, c), history.normal_stiffness);
    const T kn = history.normal_stiffness;
    const T kt = tangential_stiffness_ratio * kn;
    const T elastic = kn * g.overlap;
    const T normal_dashpot = c.plastic ? T(g.effective_mass * (0.5 / dt))
                                       : T(c.normal_damping * lane::sqrt(g.effective_mass * kn));
    const T normal = lane::max(T(0.0), elastic + normal_dashpot * g.normal_speed);
    const vec3_of<T> tangential_dashpot =
        -c.tangential_damping * lane::sqrt(g.effective_mass * kt) * g.tangential_velocity;
    const vec3_of<T> tangential =
        detail::spring_force<T>(history.spring, g, kt, tangential_dashpot, T(c.friction * normal));
    return {normal, elastic, tangential};
  }

  double normal_energy(const geometry& g, const coefficients& c) const noexcept {
    return 0.5 * stiffness(g, c) * g.overlap * g.overlap;
  }

  double tangential_energy(const geometry& g, const coefficients& c,
                           const history_type& history) const noexcept {
    return 0.5 * tangential_stiffness_ratio * stiffness(g, c) *
           history.spring.displacement.squaredNorm();
  }
};

}  // namespace pebble::contact
