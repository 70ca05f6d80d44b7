// Moving plane walls: a sphere squeezed quasi-statically between a static floor and a ceiling
// that moves down, against the Hertz force of the two contacts in series; the wall forces; the
// work the moving wall does, in the energy ledger; the time-step helpers of such a scene.
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <support/scenes.hpp>

namespace {

using namespace pebble;
using squeeze_config =
    test::bundle<contact::hertz_mindlin, rolling::none, integrate::velocity_verlet, true>;

}  // namespace

TEST_CASE("a sphere squeezed between a static and a moving plane carries the Hertz force") {
  const test::glass_and_wall m;
  simulation<squeeze_config> sim(m.mats);
  const double r = 0.005, gap = 2e-4, speed = 1e-3;
  sim.add(shape::sphere{r}, m.glass, {0, 0, r});
  const auto floor = sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, m.steel);
  const auto ceiling = sim.add_wall(wall::plane{{0, 0, 2 * r + gap}, {0, 0, -1}}, m.steel);
  sim.set_wall_velocity(ceiling, {0, 0, -speed});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(5e-5);  // far smaller than the gap: the ceiling must enter the candidate lists by itself

  // Glass on steel, E* from PHYSICS.md; each contact takes half of the approach.
  const double e_glass = m.mats[m.glass].young_modulus,
               e_star = 1 / ((1 - 0.09) / e_glass + (1 - 0.09) / 2.1e11);
  double wall_work = 0;
  vec3 previous_force = sim.wall_force(ceiling);
  while (sim.time() < (gap + 4e-5) / speed) {
    sim.step();
    // Trapezoid rule for the work of the ceiling on the sphere: (-F_on_wall) . v_wall dt.
    wall_work += 0.5 * sim.time_step() *
                 (-(previous_force + sim.wall_force(ceiling))).dot(vec3(0, 0, -speed));
    previous_force = sim.wall_force(ceiling);
  }
  const double approach = speed * sim.time() - gap;
  const double hertz = 4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(0.5 * approach, 1.5);
  REQUIRE(approach > 3e-5);
  CHECK(sim.wall(ceiling).point.z() == doctest::Approx(2 * r + gap - speed * sim.time()));
  CHECK(sim.wall_force(ceiling).z() == pebble::test::relative(hertz, 0.01));
  CHECK(sim.wall_force(floor).z() == pebble::test::relative(-hertz, 0.01));
  CHECK(std::abs(sim.position({0}).z() - 0.5 * (2 * r + gap - speed * sim.time())) <
        1e-3 * approach);

  // The ledger books the ceiling's work as wall work and still balances the kinetic energy.
  const energy_ledger& l = sim.ledger();
  const observables o = observe(sim);
  CHECK(l.wall_work == pebble::test::relative(wall_work, 0.01));
  CHECK(std::abs(o.kinetic_translational + o.kinetic_rotational -
                 sim.ledger_initial_kinetic_energy() - l.total_work()) <= 1e-12 * l.wall_work);

  // Stopping the ceiling keeps the load.
  sim.set_wall_velocity(ceiling, vec3::Zero());
  const double held = sim.wall(ceiling).point.z();
  for (int k = 0; k < 2000; ++k) sim.step();
  CHECK(sim.wall(ceiling).point.z() == held);
  CHECK(sim.wall_force(ceiling).z() == pebble::test::relative(hertz, 0.02));
}

TEST_CASE("time-step helpers: Rayleigh time and Hertz contact time of the scene") {
  const test::glass_and_wall m;
  simulation<squeeze_config> sim(m.mats);
  sim.add(shape::sphere{0.005}, m.glass, {0, 0, 0.01});
  sim.add(shape::sphere{0.002}, m.glass, {0.1, 0, 0.01});
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, m.steel);
  const auto& glass = m.mats[m.glass];
  // Smallest sphere: pi R sqrt(rho/G) / (0.1631 nu + 0.8766).
  CHECK(sim.rayleigh_time_step() ==
        doctest::Approx(M_PI * 0.002 * std::sqrt(2500 / 8.31e7) / (0.1631 * 0.3 + 0.8766)));
  // Shortest contact: the small sphere against an equal one (the steel wall is stiffer but the
  // pair has half the effective radius and mass).
  const double mass = 2500 * 4.0 / 3.0 * M_PI * std::pow(0.002, 3);
  const double pair =
      undamped_hertz_impact(1 / (2 * (1 - 0.09) / glass.young_modulus), 0.001, mass / 2, 2.0)
          .contact_time;
  const double wall =
      undamped_hertz_impact(1 / ((1 - 0.09) / glass.young_modulus + (1 - 0.09) / 2.1e11), 0.002,
                            mass, 2.0)
          .contact_time;
  CHECK(sim.hertz_contact_time(2.0) == doctest::Approx(std::min(pair, wall)));
}
