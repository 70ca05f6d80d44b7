// Every rolling model and integrator with the clump shape named by PEBBLE_TEST_SHAPE (this file
// is compiled once per shape): two spinning clumps collide with each other and with the floor.
// The energy ledger balances the kinetic energy to round-off (with the rotation scheme's own
// energy change booked as rotation_drift), no mechanism creates energy, and pair loads are equal
// and opposite and keep angular momentum (except RVD, by its definition).
#include <pebble/clumps.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <support/ledger_run.hpp>
#include <support/policy_product.hpp>
#include <support/scenes.hpp>

namespace {

using namespace pebble;
using shape_type = shape::PEBBLE_TEST_SHAPE;
using quaternion = Eigen::Quaterniond;

template <class S = shape_type>  // a template, so that the other branch is discarded
S three_spheres() {
  if constexpr (std::is_same_v<S, shape::axisymmetric_clump>)
    return shape::axisymmetric_clump("rod", {{0, 0.004}, {0.005, 0.005}, {0.01, 0.003}});
  else
    return shape::clump("ell",
                        {{{0, 0, 0}, 0.004}, {{0.006, 0, 0}, 0.004}, {{0, 0.005, 0.001}, 0.003}});
}

template <class S = shape_type>
auto turned(const vec3& axis, double angle) {
  if constexpr (std::is_same_v<S, shape::axisymmetric_clump>)
    return vec3(Eigen::AngleAxisd(angle, axis.normalized()) * vec3::UnitX());
  else
    return quaternion(Eigen::AngleAxisd(angle, axis.normalized()));
}

template <class Cfg>
simulation<Cfg> colliding_clumps(const test::glass_and_wall& m, bool floor) {
  simulation<Cfg> sim(m.mats);
  const shape_type s = three_spheres();
  sim.add(s, m.glass, {0, 0, 0.012}, turned({1, 2, 0.3}, 0.8), {0.3, 0.05, -0.4}, {20, -10, 30});
  sim.add(s, m.glass, {0.016, 0.003, 0.014}, turned({0.2, -1, 1}, 2.1), {-0.4, 0, -0.2},
          {-15, 25, 5});
  if (floor) sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, m.steel);
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.1 * sim.rayleigh_time_step());
  return sim;
}

}  // namespace

TEST_CASE_TEMPLATE_DEFINE("clumps: the energy ledger balances and no mechanism creates energy", Cfg,
                          ledger) {
  const test::glass_and_wall m;
  auto sim = colliding_clumps<Cfg>(m, true);
  const test::ledger_run r = test::run_with_ledger(sim, 6000);
  const energy_ledger& l = sim.ledger();
  REQUIRE(r.contact_steps > 200);
  CHECK(r.worst_imbalance <= 1e-12 * r.largest_work);
  CHECK(l.normal_damping > 0);
  CHECK(r.least_damping >= -1e-12 * r.largest_work);
  CHECK(-l.tangential_work - sim.contact_elastic_energy().second > 0);
  CHECK(r.least_rolling >= -1e-12 * r.largest_work);
  // The splitting's energy error over the run is tiny next to what the contacts move.
  CHECK(std::abs(l.rotation_drift) < 1e-6 * r.largest_work);
}

TEST_CASE_TEMPLATE_DEFINE("clumps: pair loads are equal and opposite and balance angular momentum",
                          Cfg, symmetry) {
  const test::glass_and_wall m;
  auto sim = colliding_clumps<Cfg>(m, false);
  std::size_t touching = 0;
  for (int k = 0; k < 4000; ++k) {
    sim.step();
    if (observe(sim).particle_contacts == 0) continue;
    ++touching;
    CHECK((sim.force({0}) + sim.force({1})).norm() == 0.0);
    const vec3 balance = sim.torque({0}) + sim.torque({1}) +
                         sim.position({0}).cross(sim.force({0})) +
                         sim.position({1}).cross(sim.force({1}));
    const double scale = sim.torque({0}).norm() + sim.torque({1}).norm() + 1e-30;
    if constexpr (rolling::conserves_angular_momentum<typename Cfg::rolling>)
      CHECK(balance.norm() <= 1e-10 * scale);
  }
  REQUIRE(touching > 20);
}

using shape_product = pebble::test::product_for_shape<shape_type>;
TEST_CASE_TEMPLATE_APPLY(ledger, shape_product);
TEST_CASE_TEMPLATE_APPLY(symmetry, shape_product);
