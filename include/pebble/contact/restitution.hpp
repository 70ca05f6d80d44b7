#pragma once
// From a requested coefficient of restitution to the damping of a spring-dashpot normal law whose
// total force is clamped at zero (no attraction). docs/physics/contact.md, "Restitution".
//
// The clamp ends a contact when the force vanishes, before the overlap does, so the damping
// ratio of EDEM's formula, beta = ln e / sqrt(ln^2 e + pi^2) (exact for the unclamped linear
// dashpot), gives a rebound faster than requested (asked 0.2, achieved 0.325). For both laws of
// pebble the achieved restitution depends on the damping alone, not on the impact speed, the
// masses or the moduli (Schwager & Poeschel 2007 for the linear law; for Hertz with damping
// proportional to sqrt(S_n m*) the scaling below shows it): in units where the stiffness, the
// effective mass and the impact speed are 1, the impact is
//   x'' = -max(0, x^p + gamma x^q x'),  x(0) = 0, x'(0) = 1,
// with p = 1, q = 0 for the linear law and p = 3/2, q = 1/4 for Hertz. The achieved restitution is
// -x' when the force first vanishes while the surfaces separate. It falls monotonically from 1 at
// gamma = 0 towards 0 as gamma grows without bound; the damping for a requested e is found by
// inverting it (regula falsi on a bracket), once per material pair.
#include <pebble/core/error.hpp>

#include <cmath>
#include <mutex>
#include <numbers>
#include <string_view>
#include <utility>
#include <vector>

namespace pebble::contact {

/// How a law's normal dashpot follows from the pair's restitution e.
enum class damping_rule {
  /// The damping whose achieved restitution, with the clamp, is e (the default); e = 0 is a
  /// fully plastic normal impact.
  achieved_restitution,
  /// EDEM's and LIGGGHTS' formula taken literally: beta = ln e / sqrt(ln^2 e + pi^2) (beta = -1
  /// at e = 0); the clamp then makes the achieved restitution higher than e for every e < 1.
  edem_formula,
};

/// The shape of a clamped normal law in the units above: force x^p + gamma x^q v.
struct normal_law_form {
  double elastic_exponent;  ///< p
  double damping_exponent;  ///< q
};
inline constexpr normal_law_form linear_form{1.0, 0.0};
inline constexpr normal_law_form hertz_form{1.5, 0.25};

/// Throws invalid_parameter unless `rule` is one of the damping rules; `name` is the parameter.
inline void require_damping_rule(std::string_view name, damping_rule rule) {
  if (rule != damping_rule::achieved_restitution && rule != damping_rule::edem_formula)
    throw invalid_parameter(
        pebble::detail::concat(name, " = ", static_cast<int>(rule),
                               " is not a damping_rule (achieved_restitution or edem_formula)"));
}

/// beta of EDEM's formula, in [-1, 0]; -1 at e = 0 (the limit of the formula).
inline double edem_damping_ratio(double restitution) noexcept {
  if (restitution <= 0) return -1.0;
  const double log_e = std::log(restitution);
  return log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
}

namespace detail {

inline double power(double x, double exponent) noexcept {
  if (exponent == 0) return 1;
  if (exponent == 1) return x;
  if (exponent == 1.5) return x * std::sqrt(x);
  if (exponent == 0.25) return std::sqrt(std::sqrt(x));
  return std::pow(x, exponent);
}

}  // namespace detail

/// The restitution achieved by the clamped law `form` with dimensionless damping gamma >= 0:
/// classical Runge-Kutta at a step of 1/5000 of the unit time (at most 1/(20 gamma) when the
/// damping is strong), the end of contact located by cubic Hermite interpolation inside the
/// last step. Against the closed form of the linear law (Schwager & Poeschel 2007) it agrees to
/// 2e-10 (tests/verification/restitution.cpp).
inline double clamped_restitution(normal_law_form form, double gamma) noexcept {
  if (gamma <= 0) return 1.0;
  const auto clamped_force = [&](double x, double v) {
    return x >= 0 ? detail::power(x, form.elastic_exponent) +
                        gamma * detail::power(x, form.damping_exponent) * v
                  : 0.0;
  };
  const double h = std::min(2e-4, 0.05 / gamma);
  double x = 0, v = 1;
  for (long k = 0; k < 100000000; ++k) {
    const auto acc = [&](double xx, double vv) { return -std::max(0.0, clamped_force(xx, vv)); };
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    const double fn = xn > 0 ? clamped_force(xn, vn) : -1.0;
    if (vn < 0 && fn <= 0) {
      // The force crossed zero inside this step. With the force f(s) along the step nearly
      // linear there, locate the root by a secant on f, then take v at that point from the
      // cubic Hermite interpolant of v (v' = -max(0, f) is known at both ends).
      const double f0 = clamped_force(x, v);
      const double s = xn > 0 ? f0 / (f0 - fn) : 1.0;
      const double a0 = -std::max(0.0, f0), a1 = -std::max(0.0, fn);  // a1 = 0: fn <= 0
      const double s2 = s * s, s3 = s2 * s;
      const double crossing = (2 * s3 - 3 * s2 + 1) * v + (s3 - 2 * s2 + s) * h * a0 +
                              (-2 * s3 + 3 * s2) * vn + (s3 - s2) * h * a1;
      return -crossing;
    }
    x = xn;
    v = vn;
  }
  return 0.0;  // not reached: every contact ends
}

/// The dimensionless damping gamma whose clamped impact achieves `restitution` in (0, 1]
/// (gamma = 0 for e = 1). Results are remembered per form and restitution: a scene has few pairs
/// and many simulations of a program share them.
inline double damping_for_restitution(normal_law_form form, double restitution) {
  pebble::detail::require_in_range("damping_for_restitution: restitution", restitution, 0.0,
                                   pebble::detail::bound::open, 1.0, pebble::detail::bound::closed);
  if (restitution == 1) return 0.0;
  struct remembered {
    double p, q, e, gamma;
  };
  static std::mutex lock;
  static std::vector<remembered> known;
  {
    const std::scoped_lock guard(lock);
    for (const remembered& r : known)
      if (r.p == form.elastic_exponent && r.q == form.damping_exponent && r.e == restitution)
        return r.gamma;
  }
  // Bracket: e(0) = 1 > e; grow the upper end from EDEM's linear value until e(hi) < e.
  double lo = 0, e_lo = 1;
  double hi = std::max(0.1, -2 * edem_damping_ratio(restitution)), e_hi;
  while ((e_hi = clamped_restitution(form, hi)) > restitution) {
    lo = hi;
    e_lo = e_hi;
    hi *= 2;
  }
  // Illinois regula falsi on e(gamma) - e.
  double gamma = hi;
  int side = 0;
  for (int k = 0; k < 100 && hi - lo > 1e-13 * hi; ++k) {
    gamma = (lo * (e_hi - restitution) - hi * (e_lo - restitution)) / (e_hi - e_lo);
    const double e = clamped_restitution(form, gamma);
    if (std::abs(e - restitution) < 1e-12) break;
    if (e > restitution) {
      lo = gamma;
      e_lo = e;
      if (side == -1) e_hi = restitution + 0.5 * (e_hi - restitution);
      side = -1;
    } else {
      hi = gamma;
      e_hi = e;
      if (side == 1) e_lo = restitution + 0.5 * (e_lo - restitution);
      side = 1;
    }
  }
  const std::scoped_lock guard(lock);
  known.push_back({form.elastic_exponent, form.damping_exponent, restitution, gamma});
  return gamma;
}

}  // namespace pebble::contact
