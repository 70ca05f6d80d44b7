// Random insertion: to a count, a mass and a packing fraction, inside the region and clear of
// every particle and wall (checked pair by pair), a full region reported as such, the same
// places from the same seed, uniform draws in a cylinder, and bad requests refused.
#include <pebble/insert/fill.hpp>
#include <pebble/insert/regions.hpp>
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <support/errors.hpp>
#include <support/gaps.hpp>
#include <support/scenes.hpp>
#include <vector>

namespace {

using namespace pebble;
using insert::fill_target;
using insert::size_distribution;

struct vessel_config : test::bundle<> {
  using walls = pebble::walls<wall::plane, wall::cylinder>;
};

}  // namespace

TEST_CASE("a box filled to a count: every sphere inside, none overlapping another") {
  const test::glass_and_wall m;
  simulation<vessel_config> sim(m.mats);
  const particle_id big = sim.add(shape::sphere{0.005}, m.glass, {0.015, 0.015, 0.015});
  insert::random_stream random(11);
  const insert::box_region box{{0, 0, 0}, {0.03, 0.03, 0.03}};
  const auto report = insert::fill(sim, box, size_distribution::uniform(1e-3, 2e-3), m.glass,
                                   fill_target::count(500), random);
  CHECK(report.complete);
  CHECK(report.placed == 500);
  CHECK(sim.size() == 501);
  CHECK(test::smallest_element_gap(sim) >= 0);
  double mass = 0;
  for (const particle_id p : sim.particles()) {
    if (p == big) continue;
    CHECK(box.holds(sim.position(p), sim.radius(p)));
    mass += sim.mass(p);
  }
  CHECK(report.mass == pebble::test::relative(mass, 1e-12));
}

TEST_CASE("filled to a mass and to a packing fraction; walls keep the spheres in the vessel") {
  const test::glass_and_wall m;
  simulation<vessel_config> sim(m.mats);
  // A vessel of radius 10 mm inside a box region of 30 mm: places outside it are refused.
  sim.add_wall(wall::cylinder{.base = {0.015, 0.015, 0}, .radius = 0.01, .length = 0.04}, m.steel);
  sim.add_wall(wall::plane{}, m.steel);
  insert::random_stream random(3);
  const auto sizes = size_distribution::uniform(1e-3, 1.5e-3);
  const auto by_mass = insert::fill(sim, insert::box_region{{0, 0, 0}, {0.03, 0.03, 0.02}}, sizes,
                                    m.glass, fill_target::mass(2e-3), random);
  CHECK(by_mass.complete);
  const double largest_mass = 2500 * 4.0 / 3.0 * 3.14159265358979 * std::pow(0.75e-3, 3);
  CHECK(by_mass.mass >= 2e-3);
  CHECK(by_mass.mass < 2e-3 + largest_mass);
  for (const particle_id p : sim.particles()) {
    const vec3 x = sim.position(p) - vec3(0.015, 0.015, 0);
    CHECK(std::hypot(x.x(), x.y()) <= 0.01 - sim.radius(p));
  }
  const insert::cylinder_region upper{.base = {0.015, 0.015, 0.02}, .radius = 0.01, .length = 0.02};
  const auto packed =
      insert::fill(sim, upper, sizes, m.glass, fill_target::packing_fraction(0.2), random);
  CHECK(packed.complete);
  CHECK(packed.volume >= 0.2 * upper.volume());
  CHECK(test::smallest_element_gap(sim) >= 0);
}

TEST_CASE("a region that cannot take what is asked is reported, not looped on") {
  const test::glass_and_wall m;
  simulation<vessel_config> sim(m.mats);
  insert::random_stream random(5);
  const auto report = insert::fill(sim, insert::box_region{{0, 0, 0}, {0.02, 0.02, 0.02}},
                                   size_distribution::uniform(4e-3, 5e-3), m.glass,
                                   fill_target::count(1000), random, 200);
  CHECK_FALSE(report.complete);
  CHECK(report.placed > 10);
  CHECK(report.placed < 100);  // spheres of 4.5 mm fill a 20 mm cube at most ~0.64 * 8000 / 48
  CHECK(sim.size() == report.placed);
}

TEST_CASE("the same seed gives the same places; a cylinder's draws are uniform in its volume") {
  const test::glass_and_wall m;
  const auto places = [&](std::uint64_t seed) {
    simulation<vessel_config> sim(m.mats);
    insert::random_stream random(seed);
    insert::fill(sim, insert::box_region{{0, 0, 0}, {0.02, 0.02, 0.02}},
                 size_distribution::uniform(1e-3, 2e-3), m.glass, fill_target::count(50), random);
    std::vector<vec3> x;
    for (const particle_id p : sim.particles()) x.push_back(sim.position(p));
    return x;
  };
  CHECK(places(9) == places(9));
  CHECK(places(9) != places(10));
  // Uniform in a cylinder: the mean of rho^2 is R^2 / 2, of the axial position L / 2.
  insert::cylinder_region c{.base = {1, 2, 3}, .axis = {0, 1, 1}, .radius = 0.5, .length = 2};
  c.prepare("test");
  insert::random_stream random(1);
  const int n = 100000;
  double rho2 = 0, along = 0;
  for (int k = 0; k < n; ++k) {
    const vec3 offset = c.draw(random) - c.base;
    const double a = offset.dot(c.axis);
    along += a / n;
    rho2 += (offset - a * c.axis).squaredNorm() / n;
  }
  CHECK(std::abs(rho2 - 0.125) < 4 * 0.25 / std::sqrt(12.0 * n));  // rho^2 is uniform in [0, R^2]
  CHECK(std::abs(along - 1.0) < 4 * 2 / std::sqrt(12.0 * n));
}

TEST_CASE("bad fills are refused, naming the parameter") {
  const test::glass_and_wall m;
  simulation<vessel_config> sim(m.mats);
  insert::random_stream random(1);
  const auto sizes = size_distribution::uniform(1e-3, 2e-3);
  using test::contains;
  using test::message_of;
  CHECK(contains(message_of<invalid_parameter>([&] {
                   insert::fill(sim, insert::box_region{{0, 0, 0}, {0.02, 0, 0.02}}, sizes, m.glass,
                                fill_target::count(5), random);
                 }),
                 "insert::fill: region: high[1] = 0; allowed range (low[1] = 0, inf)"));
  CHECK(contains(message_of<invalid_parameter>([&] {
                   insert::fill(sim, insert::box_region{{0, 0, 0}, {0.02, 0.02, 0.02}}, sizes,
                                m.glass, fill_target::packing_fraction(1.2), random);
                 }),
                 "insert::fill: packing fraction = 1.2"));
  CHECK(contains(message_of<invalid_parameter>([&] {
                   insert::fill(sim, insert::cylinder_region{.radius = 0.01}, sizes, m.glass,
                                fill_target::count(5), random);
                 }),
                 "insert::fill: region: length = 0"));
  CHECK(contains(message_of<invalid_parameter>([&] {
                   insert::fill(sim, insert::box_region{{0, 0, 0}, {0.02, 0.02, 0.02}}, sizes,
                                m.glass, fill_target::count(0), random);
                 }),
                 "insert::fill: target amount = 0"));
}
