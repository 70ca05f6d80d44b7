// Free flight and bouncing against closed forms.
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <support/reference.hpp>

namespace {

using namespace pebble;

}  // namespace

TEST_CASE_TEMPLATE("free fall follows the integrator's closed form to round-off", Integrator,
                   integrate::velocity_verlet, integrate::symplectic_euler) {
  materials mats;
  const auto glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  mats.pair(glass, glass, {.restitution = 0.5});
  simulation<test::bundle<contact::hertz_mindlin, rolling::none, Integrator>> sim(mats);
  const vec3 x0(0.1, -0.2, 3.0), v0(0.3, -0.2, 1.5), g(0, 0, -9.81);
  sim.add(shape::sphere{0.005}, glass, x0, v0, {1, 2, 3});
  sim.gravity(g);
  const double h = 1e-4;
  sim.time_step(h);
  for (int n = 1; n <= 5000; ++n) {
    sim.step();
    const double t = n * h;
    // Verlet integrates a constant acceleration exactly; symplectic Euler lands h t g / 2 low.
    const vec3 expected = std::is_same_v<Integrator, integrate::velocity_verlet>
                              ? vec3(x0 + v0 * t + 0.5 * g * t * t)
                              : vec3(x0 + v0 * t + 0.5 * g * t * (t + h));
    if (n % 500 == 0) {
      CAPTURE(n);
      CHECK((sim.position({0}) - expected).norm() <= 1e-13 * n * expected.norm());
      CHECK((sim.velocity({0}) - (v0 + g * t)).norm() <= 1e-13 * n * v0.norm());
      CHECK(sim.angular_velocity({0}) == vec3(1, 2, 3));
    }
  }
}

TEST_CASE("bouncing ball: apex heights (h - r) e^(2k) + r") {
  const double r = 0.005, h0 = 0.1, e = 0.8, g = 9.81, density = 2500;
  materials mats;
  const auto glass = mats.add({.density = density, .young_modulus = 7e10, .poisson_ratio = 0.25});
  const auto rigid = mats.add_rigid();
  mats.pair(glass, glass, {.restitution = e});
  mats.pair(glass, rigid, {.restitution = e});
  simulation<test::bundle<>> sim(mats);
  sim.add(shape::sphere{r}, glass, {0, 0, h0});
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, rigid);
  sim.gravity({0, 0, -g});
  // The default damping rule achieves the requested restitution at any impact speed
  // (normal_impact.cpp), so each rebound keeps e^2 of the fall height. 200 steps per contact.
  const double mass = density * 4.0 / 3.0 * M_PI * r * r * r, e_star = 7e10 / (1 - 0.0625);
  const double v1 = std::sqrt(2 * g * (h0 - r));
  const double t_c = undamped_hertz_impact(e_star, r, mass, v1).contact_time;
  sim.time_step(t_c / 200);
  double apex = 0;
  bool rising = false;
  for (int k = 1; k <= 4;) {
    sim.step();
    const double z = sim.position({0}).z(), vz = sim.velocity({0}).z();
    if (vz > 0 && z > r) {
      rising = true;
      apex = std::max(apex, z);
    }
    if (rising && vz < 0) {
      CAPTURE(k);
      // 0.2 %: gravity acts during the 20 us contacts, and the rebound starts at the overlap
      // where the force vanishes, not at zero overlap.
      CHECK(apex == pebble::test::relative((h0 - r) * std::pow(e, 2 * k) + r, 0.002));
      rising = false;
      apex = 0;
      ++k;
    }
  }
}
