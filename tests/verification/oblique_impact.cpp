// Oblique impact of a sphere on a rigid plane in gross sliding (Maw, Barber & Fawcett 1976;
// the sliding regime of Thornton's benchmark tests): the tangential impulse is mu times the
// normal impulse, which fixes the rebound spin and the tangential restitution.
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <support/impact.hpp>

namespace {

using namespace pebble;

}  // namespace

TEST_CASE_TEMPLATE("oblique impact in gross sliding: rebound spin and tangential restitution",
                   Contact, contact::hertz_mindlin, contact::hookean) {
  const double r = 0.005, density = 2500, mu = 0.2, e = 0.5, vn = 1.0, vt = 3.0;
  materials mats;
  const auto glass = mats.add({.density = density, .young_modulus = 7e10, .poisson_ratio = 0.25});
  const auto rigid = mats.add_rigid();
  mats.pair(glass, glass, {.restitution = e, .friction = mu});
  mats.pair(glass, rigid, {.restitution = e, .friction = mu});
  // Gross sliding throughout needs vt > 7/2 mu (1 + e) vn.
  REQUIRE(vt > 3.5 * mu * (1 + e) * vn);

  const double mass = density * 4.0 / 3.0 * M_PI * r * r * r;
  const double e_star = 1 / ((1 - 0.0625) / 7e10);
  const double hookean_k = 1e7;
  // The default damping rule achieves the requested restitution (normal_impact.cpp).
  const double achieved = e;
  double contact_time = 0;
  Contact law{};
  if constexpr (std::is_same_v<Contact, contact::hookean>) {
    law = contact::hookean{.normal_stiffness = hookean_k};
    contact_time = M_PI / std::sqrt(hookean_k / mass);
  } else {
    contact_time = undamped_hertz_impact(e_star, r, mass, vn).contact_time;
  }

  const auto [v, w] = test::run_oblique<test::bundle<Contact>>(law, mats, glass, rigid, vn, vt,
                                                               contact_time / 4000);
  const double normal_impulse = mass * (1 + achieved) * vn;
  // The normal rebound is e vn; the tangential change is mu times the normal impulse.
  CHECK(v.z() == pebble::test::relative(achieved * vn, 1e-3));
  CHECK(v.x() == pebble::test::relative(vt - mu * normal_impulse / mass, 0.01));
  // Spin: mu J_n R / I = 5/2 mu (1 + e) vn / R, about +y for motion along +x.
  CHECK(w.y() == pebble::test::relative(2.5 * mu * (1 + achieved) * vn / r, 0.01));
  CHECK(std::abs(w.x()) + std::abs(w.z()) <= 1e-9 * std::abs(w.y()));
  // Tangential restitution of the contact point: 1 - 7/2 mu (1 + e) vn / vt.
  const double contact_point_after = v.x() - r * w.y();
  CHECK(contact_point_after / vt ==
        pebble::test::relative(1 - 3.5 * mu * (1 + achieved) * vn / vt, 0.01));
}
