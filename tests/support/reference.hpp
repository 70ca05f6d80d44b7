#pragma once
// Reference solutions computed independently of the library: the normal impact of two bodies
// under a damped, clamped normal law, integrated by classical Runge-Kutta at a step far below
// the library's, with the end of contact located by linear interpolation inside the last step.
#include <algorithm>
#include <cmath>

namespace pebble::test {

struct impact_reference {
  double restitution;   ///< rebound speed / approach speed
  double contact_time;  ///< s, from first touch until the force vanishes for good
  double max_overlap;   ///< m
};

/// m x'' = -F(x, x'), F = max(0, f(x, x')), x = overlap, from x = 0, x' = v0 until the force
/// is zero while separating (afterwards nothing acts, so the speed then is the rebound speed).
template <class NormalForce>
impact_reference reference_impact(NormalForce f, double mass, double v0,
                                  double contact_time_guess) {
  const double h = contact_time_guess / 400000;
  const auto force = [&](double x, double v) { return x > 0 ? std::max(0.0, f(x, v)) : 0.0; };
  double x = 0, v = v0, t = 0, peak = 0;
  for (;;) {
    const auto acc = [&](double xx, double vv) { return -force(xx, vv) / mass; };
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    peak = std::max(peak, xn);
    const double fn = xn > 0 ? f(xn, vn) : -1.0;
    if (vn < 0 && fn <= 0) {
      // Force (or overlap) crossed zero inside this step: interpolate the crossing.
      const double f0 = f(x, v);
      const double s = f0 / (f0 - fn);
      return {-(v + s * (vn - v)) / v0, t + s * h, peak};
    }
    x = xn;
    v = vn;
    t += h;
  }
}

/// Hertz normal law of PHYSICS.md written out again here, independently of the library.
inline auto hertz_normal_law(double effective_young, double effective_radius, double mass,
                             double restitution) {
  const double beta =
      std::log(restitution) / std::sqrt(std::pow(std::log(restitution), 2) + M_PI * M_PI);
  return [=](double x, double v) {
    const double sn = 2 * effective_young * std::sqrt(effective_radius * x);
    return 4.0 / 3.0 * effective_young * std::sqrt(effective_radius) * std::pow(x, 1.5) -
           2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(sn * mass) * v;
  };
}

inline auto hookean_normal_law(double stiffness, double mass, double restitution) {
  const double gamma = 2 * std::sqrt(mass * stiffness) * (-std::log(restitution)) /
                       std::sqrt(std::pow(std::log(restitution), 2) + M_PI * M_PI);
  return [=](double x, double v) { return stiffness * x + gamma * v; };
}

}  // namespace pebble::test
