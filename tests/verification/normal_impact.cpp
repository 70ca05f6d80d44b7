// Normal impacts against analytic and independently integrated references: the undamped Hertz
// impact (Johnson 1985), the restitution EDEM's damping formula achieves with the clamp, and the
// requested restitution achieved by the default damping rule, e = 0 included.
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <support/approx.hpp>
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
      CHECK(got.max_overlap == pebble::test::relative(expected.max_overlap, 0.005));
      CHECK(got.max_force == pebble::test::relative(expected.max_force, 0.005));
      CHECK(got.contact_time == pebble::test::relative(expected.contact_time, 0.005));
      CHECK(got.restitution == pebble::test::relative(1.0, 1e-4));
    }
  }
}

TEST_CASE_TEMPLATE("EDEM's damping formula: the restitution matches the clamp-aware reference",
                   Integrator, integrate::velocity_verlet, integrate::symplectic_euler) {
  constexpr auto edem = contact::damping_rule::edem_formula;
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
          {.damping = edem}, m, true, v, guess, 4000);
      CHECK(std::abs(got.restitution - ref.restitution) <= 1e-3);
      if (k == 10) CHECK(ref.restitution == pebble::test::relative(1.0, 1e-9));
      if (k < 10) CHECK(ref.restitution > e);  // the clamp only ever raises it
    }
    SUBCASE("Hookean") {
      const contact::hookean law{.normal_stiffness = 2e5, .damping = edem};
      const double t = M_PI / std::sqrt(2e5 / mass);
      const auto ref = test::reference_impact(test::hookean_normal_law(2e5, mass, e), mass, v, t);
      const auto got = impact<test::bundle<contact::hookean, rolling::none, Integrator>>(
          law, m, true, v, t, 4000);
      CHECK(std::abs(got.restitution - ref.restitution) <= 1e-3);
      if (k < 10) CHECK(ref.restitution > e);
    }
  }
}

TEST_CASE("the clamped linear impact integrated once per pair agrees with its closed form") {
  // Schwager & Poeschel (2007), Phys. Rev. E 75, 051304: the clamped linear dashpot with
  // damping ratio zeta ends its contact when the force vanishes; with w = sqrt(1 - zeta^2),
  // e = exp(-zeta/w (pi - atan(2 zeta w / (1 - 2 zeta^2)))) below zeta = 1/sqrt(2),
  // e = exp(-zeta/w atan(2 zeta w / (2 zeta^2 - 1))) up to zeta = 1 and, overdamped with
  // W = sqrt(zeta^2 - 1), e = exp(-zeta/W ln((zeta + W)/(zeta - W))).
  const auto closed_form = [](double zeta) {
    if (zeta < 1) {
      const double w = std::sqrt(1 - zeta * zeta);
      const double angle = zeta * zeta < 0.5
                               ? M_PI - std::atan(2 * zeta * w / (1 - 2 * zeta * zeta))
                               : std::atan(2 * zeta * w / (2 * zeta * zeta - 1));
      return std::exp(-zeta / w * angle);
    }
    const double big_w = std::sqrt(zeta * zeta - 1);
    return std::exp(-zeta / big_w * std::log((zeta + big_w) / (zeta - big_w)));
  };
  for (double zeta : {0.01, 0.1, 0.3, 0.6, 0.8, 0.95, 1.5, 4.0, 12.0}) {
    CAPTURE(zeta);
    CHECK(contact::clamped_restitution(contact::linear_form, 2 * zeta) ==
          pebble::test::relative(closed_form(zeta), 1e-8));
  }
  // The inversion returns the damping that gives back the requested value.
  for (double e : {0.001, 0.05, 0.5, 0.97}) {
    CAPTURE(e);
    const double linear = contact::damping_for_restitution(contact::linear_form, e);
    CHECK(closed_form(linear / 2) == pebble::test::relative(e, 1e-8));
    const double hertz = contact::damping_for_restitution(contact::hertz_form, e);
    CHECK(contact::clamped_restitution(contact::hertz_form, hertz) ==
          pebble::test::relative(e, 1e-9));
  }
}

TEST_CASE_TEMPLATE("the requested restitution is the achieved one, e = 0 ... 1", Integrator,
                   integrate::velocity_verlet, integrate::symplectic_euler) {
  // Glass bead of R = 5 mm at 1 m/s on a rigid plane and against an equal bead, 4000 steps per
  // undamped contact: achieved e within 1e-3 of the requested one for both laws; e = 0 ends
  // with the bodies at rest relative to each other (fully plastic).
  const double r = 0.005, mass = 2500 * 4.0 / 3.0 * M_PI * r * r * r, v = 1.0;
  for (int k = 0; k <= 10; ++k) {
    const double e = 0.1 * k;
    const test::glass_and_wall m({.restitution = e, .friction = 0.0},
                                 {.restitution = e, .friction = 0.0});
    const double e_star = 1 / ((1 - 0.09) / m.mats[m.glass].young_modulus);
    for (bool on_wall : {true, false}) {
      CAPTURE(e);
      CAPTURE(on_wall);
      const double guess = on_wall
                               ? undamped_hertz_impact(e_star, r, mass, v).contact_time
                               : undamped_hertz_impact(e_star / 2, r / 2, mass / 2, v).contact_time;
      const auto hertz = impact<test::bundle<contact::hertz_mindlin, rolling::none, Integrator>>(
          {}, m, on_wall, v, guess, 4000);
      CHECK(std::abs(hertz.restitution - e) <= 1e-3);
      const contact::hookean law{.normal_stiffness = 2e5};
      const double t = M_PI / std::sqrt(2e5 / (on_wall ? mass : mass / 2));
      const auto linear = impact<test::bundle<contact::hookean, rolling::none, Integrator>>(
          law, m, on_wall, v, t, 4000);
      CHECK(std::abs(linear.restitution - e) <= 1e-3);
    }
  }
}
