// Normal impacts against analytic and independently integrated references: the undamped Hertz
// impact (Johnson 1985) and the achieved restitution of both contact laws with the clamp.
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <support/bundle.hpp>
#include <support/impact.hpp>
#include <support/reference.hpp>
#include <support/scenes.hpp>

namespace {

using namespace pebble;

/// The shared impact scene with dt = contact_time_guess / steps_per_contact.
template <class Cfg>
test::measured_impact impact(typename Cfg::contact law, const test::glass_and_wall& m, bool on_wall,
                             double v, double contact_time_guess, double steps_per_contact) {
  return test::run_impact<Cfg>(law, m.mats, m.glass,
                               on_wall ? std::optional(m.rigid) : std::nullopt, v,
                               contact_time_guess / steps_per_contact);
}

}  // namespace

TEST_CASE("undamped Hertz impact: peak overlap, peak force and contact time (Johnson 1985)") {
  // e = 1 makes beta = 0: the pure Hertz law. Tolerance 0.5 % at 2000 steps per contact.
  const test::glass_and_wall m({.restitution = 1.0, .friction = 0.0},
                               {.restitution = 1.0, .friction = 0.0});
  const auto& glass = m.mats[m.glass];
  const double e_star_pair = 1 / (2 * (1 - 0.09) / glass.young_modulus);
  const double e_star_wall = 1 / ((1 - 0.09) / glass.young_modulus);
  const double r = 0.005, mass = 2500 * 4.0 / 3.0 * M_PI * r * r * r;
  for (double v : {0.2, 1.0, 5.0}) {
    for (bool on_wall : {false, true}) {
      CAPTURE(v);
      CAPTURE(on_wall);
      const hertz_impact expected = on_wall
                                        ? undamped_hertz_impact(e_star_wall, r, mass, v)
                                        : undamped_hertz_impact(e_star_pair, r / 2, mass / 2, v);
      const test::measured_impact got = impact<test::bundle<contact::hertz_mindlin>>(
          {}, m, on_wall, v, expected.contact_time, 2000);
      CHECK(got.max_overlap == doctest::Approx(expected.max_overlap).epsilon(0.005));
      CHECK(got.max_force == doctest::Approx(expected.max_force).epsilon(0.005));
      CHECK(got.contact_time == doctest::Approx(expected.contact_time).epsilon(0.005));
      CHECK(got.restitution == doctest::Approx(1.0).epsilon(1e-4));
    }
  }
}

TEST_CASE_TEMPLATE("achieved restitution matches the clamp-aware reference for e = 0.1 ... 1",
                   Integrator, integrate::velocity_verlet, integrate::symplectic_euler) {
  const double r = 0.005, mass = 2500 * 4.0 / 3.0 * M_PI * r * r * r, v = 1.0;
  for (int k = 1; k <= 10; ++k) {
    const double e = 0.1 * k;
    CAPTURE(e);
    const test::glass_and_wall m({.restitution = e, .friction = 0.0},
                                 {.restitution = e, .friction = 0.0});
    const double e_star = 1 / ((1 - 0.09) / m.mats[m.glass].young_modulus);
    const double guess = undamped_hertz_impact(e_star, r, mass, v).contact_time;
    SUBCASE("Hertz-Mindlin") {
      const auto ref =
          test::reference_impact(test::hertz_normal_law(e_star, r, mass, e), mass, v, guess);
      const auto got = impact<test::bundle<contact::hertz_mindlin, rolling::none, Integrator>>(
          {}, m, true, v, guess, 4000);
      CHECK(std::abs(got.restitution - ref.restitution) <= 1e-3);
      if (k == 10) CHECK(ref.restitution == doctest::Approx(1.0).epsilon(1e-9));
      if (k < 10) CHECK(ref.restitution > e);  // the clamp only ever raises it
    }
    SUBCASE("Hookean") {
      const contact::hookean law{.normal_stiffness = 2e5};
      const double t = M_PI / std::sqrt(2e5 / mass);
      const auto ref = test::reference_impact(test::hookean_normal_law(2e5, mass, e), mass, v, t);
      const auto got = impact<test::bundle<contact::hookean, rolling::none, Integrator>>(
          law, m, true, v, t, 4000);
      CHECK(std::abs(got.restitution - ref.restitution) <= 1e-3);
      if (k < 10) CHECK(ref.restitution > e);
    }
  }
}
