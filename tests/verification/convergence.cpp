// Order of convergence of each integrator on a smooth problem with an exact solution: a sphere
// resting on a rigid plane under gravity, released from 1.5 times its equilibrium overlap, so
// that it oscillates in the linear damped spring of the Hookean law without ever separating,
// while spinning on the frictionless plane against viscous rolling resistance. The overlap is
// the damped oscillator delta(t); the spin decays as w0 exp(-(mu_r R^2 / I) int F_n dt), with
// int F_n dt = k int delta dt + gamma (delta(t) - delta(0)) in closed form.
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <support/bundle.hpp>
#include <vector>

namespace {

using namespace pebble;

constexpr double r = 0.005, density = 2500, g = 9.81, k = 1e4, e = 0.3, mu_r = 0.5, w0 = 20;

struct exact_oscillator {
  double mass = density * 4.0 / 3.0 * M_PI * r * r * r;
  double inertia = 0.4 * mass * r * r;
  double gamma =
      2 * std::sqrt(mass * k) * -std::log(e) / std::sqrt(std::pow(std::log(e), 2) + M_PI * M_PI);
  double rest = mass * g / k;  // equilibrium overlap
  double a = gamma / (2 * mass), wd = std::sqrt(k / mass - a * a);
  double amplitude = 0.5 * rest, b = a * amplitude / wd;

  double overlap(double t) const {
    return rest + std::exp(-a * t) * (amplitude * std::cos(wd * t) + b * std::sin(wd * t));
  }
  double spin(double t) const {
    const double s = a * a + wd * wd, decay = std::exp(-a * t);
    const double int_cos = (decay * (-a * std::cos(wd * t) + wd * std::sin(wd * t)) + a) / s;
    const double int_sin = (decay * (-a * std::sin(wd * t) - wd * std::cos(wd * t)) + wd) / s;
    const double impulse =
        k * (rest * t + amplitude * int_cos + b * int_sin) + gamma * (overlap(t) - overlap(0));
    return w0 * std::exp(-mu_r * r * r / inertia * impulse);
  }
};

template <class Integrator>
std::pair<double, double> errors(double steps_per_period) {
  materials mats;
  const auto glass = mats.add({.density = density, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  const auto rigid = mats.add_rigid();
  mats.pair(glass, glass, {.restitution = e});
  mats.pair(glass, rigid, {.restitution = e, .friction = 0, .rolling_friction = mu_r});
  const exact_oscillator x;
  simulation<test::bundle<contact::hookean, rolling::viscous, Integrator>> sim(
      mats, contact::hookean{.normal_stiffness = k,
                             .damping = contact::damping_rule::edem_formula});  // gamma above
  sim.add(shape::sphere{r}, glass, {0, 0, r - x.overlap(0)}, vec3::Zero(), {w0, 0, 0});
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, rigid);
  sim.gravity({0, 0, -g});
  const double period = 2 * M_PI / x.wd, end = 3 * period;
  const auto steps = static_cast<int>(std::lround(3 * steps_per_period));
  sim.time_step(end / steps);
  for (int n = 0; n < steps; ++n) sim.step();
  return {std::abs((r - sim.position({0}).z()) - x.overlap(end)) / x.amplitude,
          std::abs(sim.angular_velocity({0}).x() - x.spin(end)) / w0};
}

}  // namespace

TEST_CASE_TEMPLATE("errors fall at the integrator's declared order as dt halves", Integrator,
                   integrate::velocity_verlet, integrate::symplectic_euler) {
  std::vector<std::pair<double, double>> e;
  for (double n : {100.0, 200.0, 400.0, 800.0}) e.push_back(errors<Integrator>(n));
  for (std::size_t i = 1; i < e.size(); ++i) {
    const double translation_order = std::log2(e[i - 1].first / e[i].first);
    const double rotation_order = std::log2(e[i - 1].second / e[i].second);
    CAPTURE(i);
    CAPTURE(e[i].first);
    CAPTURE(e[i].second);
    CHECK(std::abs(translation_order - Integrator::order) < 0.15);
    CHECK(std::abs(rotation_order - Integrator::order) < 0.15);
  }
}
