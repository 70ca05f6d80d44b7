#pragma once
// The energy ledger for every combination: it balances the kinetic energy to round-off (so the
// loads applied to the bodies are exactly the loads the mechanisms report), and no damping,
// friction or rolling term ever creates energy.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <support/policy_product.hpp>
#include <support/ledger_run.hpp>
#include <support/scenes.hpp>

namespace pebble::test {

/// Eight spheres thrown at each other and at the floor, spinning, under gravity.
template <class Cfg>
simulation<Cfg> colliding_cluster(const glass_and_wall& m) {
  simulation<Cfg> sim(m.mats, test_law<typename Cfg::contact>());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const vec3 centre(0.0165, 0.0055, 0.016);
  for (int k = 0; k < 8; ++k) {
    const vec3 x(0.011 * (k % 4), 0.011 * ((k / 4) % 2), 0.0052 + 0.011 * (k % 3));
    const vec3 inwards = 0.5 * (centre - x).normalized();
    sim.add(shape::sphere{0.005 - 0.0003 * (k % 3)}, m.glass, x,
            inwards + vec3(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)),
            vec3(40 * u(rng), 40 * u(rng), 40 * u(rng)));
  }
  sim.add_wall(wall::plane{vec3::Zero(), vec3::UnitZ()}, m.steel);
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.1 * sim.rayleigh_time_step());
  return sim;
}

template <class Cfg>
void check_ledger() {
  const glass_and_wall m;
  auto sim = colliding_cluster<Cfg>(m);
  const ledger_run r = run_with_ledger(sim, 8000);
  const energy_ledger& l = sim.ledger();
  REQUIRE(r.contact_steps > 500);  // the scene does collide, with itself and the floor
  // Round-off: each kick adds a few terms per contact; 1e-12 of the largest work is ~1e4 ulps.
  CHECK(r.worst_imbalance <= 1e-12 * r.largest_work);
  CHECK(l.normal_damping > 0);  // e = 0.5 dissipates
  CHECK(r.least_damping >= -1e-12 * r.largest_work);
  const double friction_dissipation = -l.tangential_work - sim.contact_elastic_energy().second;
  CHECK(friction_dissipation > 0);
  if constexpr (Cfg::rolling::active) {
    CHECK(-l.rolling_work > 0);
    CHECK(r.least_rolling >= -1e-12 * r.largest_work);
  } else {
    CHECK(l.rolling_work == 0.0);
  }
  CHECK(l.wall_work == 0.0);  // the floor does not move
}

}  // namespace pebble::test
