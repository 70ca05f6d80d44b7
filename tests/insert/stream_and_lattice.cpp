// Insertion at a rate and lattice fills: a stream follows its rate by count and by mass within
// one particle per insertion, starts and stops when told, gives the new particles its velocity
// and retries what a crowded region could not take; a face-centred cubic fill of equal spheres
// has phi = pi / (3 sqrt 2) in its interior and a simple cubic one pi / 6, with no overlaps and
// every sphere in the region; clumps on a lattice never touch at any orientation.
#include <pebble/clumps.hpp>
#include <pebble/insert/lattice.hpp>
#include <pebble/insert/stream.hpp>
#include <pebble/observe/packing.hpp>
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <support/errors.hpp>
#include <support/gaps.hpp>
#include <support/scenes.hpp>

using namespace pebble;
using insert::size_distribution;

TEST_CASE("a stream inserts at its rate, by count and by mass, between its start and stop") {
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  sim.time_step(1e-5);  // no gravity, no contacts: the particles stay where they are put
  const insert::box_region hopper{{0, 0, 0}, {0.05, 0.05, 0.05}};
  const vec3 down(0, 0, -0.5);
  insert::stream by_count(hopper, size_distribution::uniform(1e-3, 1.5e-3), m.glass,
                          insert::stream_rate::count(2000), 1, down,
                          {.start = 0.01, .stop = 0.04, .interval = 50});
  insert::stream by_mass(insert::box_region{{0.1, 0, 0}, {0.15, 0.05, 0.05}},
                         size_distribution::single(2e-3), m.glass, insert::stream_rate::mass(1e-3),
                         2, vec3::Zero(), {.start = 0, .interval = 10});
  sim.run(0.03, by_count, by_mass);
  // 2000/s for 0.02 s, inserted every 50 steps (0.5 ms): the total lags by less than one batch.
  const double due = 2000 * 0.02;
  CHECK(by_count.inserted().placed <= due);
  CHECK(by_count.inserted().placed >= due - 2000 * 5e-4);
  const double one = 2500 * 4.0 / 3.0 * std::numbers::pi * 1e-9;  // a 2 mm sphere's mass
  CHECK(by_mass.inserted().mass <= 1e-3 * 0.03 + one);
  CHECK(by_mass.inserted().mass >= 1e-3 * 0.03 - 1e-3 * 1e-4);
  CHECK(by_count.crowded() == 0);
  std::size_t moving = 0;
  for (const particle_id p : sim.particles()) moving += sim.velocity(p) == down ? 1 : 0;
  CHECK(moving == by_count.inserted().placed);
  sim.run(0.02, by_count);  // past the stop: the total is the rate times the open time
  CHECK(by_count.inserted().placed == 60);

  // A region too small for what is due: what it cannot take stays due and is tried again.
  simulation<test::bundle<>> crowded(m.mats);
  crowded.time_step(1e-5);
  insert::stream narrow(insert::box_region{{0, 0, 0}, {0.006, 0.006, 0.006}},
                        size_distribution::single(2e-3), m.glass, insert::stream_rate::count(1e5),
                        3, vec3::Zero(), {.interval = 100, .attempts = 50});
  crowded.run(0.003, narrow);
  CHECK(narrow.crowded() > 0);
  CHECK(narrow.inserted().placed == crowded.size());
  CHECK(crowded.size() <= 27);  // at most a 3 x 3 x 3 block of 2 mm spheres fits in 6 mm
  CHECK(test::contains(test::message_of([&] {
                         insert::stream bad(hopper, size_distribution::single(1e-3), m.glass,
                                            insert::stream_rate::count(0), 1);
                       }),
                       "stream: rate = 0 is outside the allowed range (0, inf)"));
}

TEST_CASE("lattice fills: fcc and simple cubic densities, no overlaps, inside the region") {
  const test::glass_and_wall m;
  const double d = 2e-3;
  // A hair over 40 mm, so that the last layer of sites (at 39 mm + round-off) fits.
  const insert::box_region box{{0, 0, 0}, vec3::Constant(0.04 + 1e-9)};
  // The interior cube, clear of the boundary layer of sites.
  const insert::box_region core{vec3::Constant(0.01), vec3::Constant(0.03)};
  {
    simulation<test::bundle<>> sim(m.mats);
    insert::random_stream random(1);
    const auto report = insert::lattice_fill(sim, box, size_distribution::single(d), m.glass,
                                             random, {.gap = 1e-9});
    CHECK(report.complete);
    CHECK(report.placed == sim.size());
    CHECK(packing_in(sim, core).fraction() ==
          pebble::test::relative(std::numbers::pi / (3 * std::sqrt(2.0)), 0.02));
    for (const particle_id p : sim.particles()) CHECK(box.holds(sim.position(p), sim.radius(p)));
  }
  {
    simulation<test::bundle<>> sim(m.mats);
    insert::random_stream random(1);
    insert::lattice_fill(sim, box, size_distribution::single(d), m.glass, random,
                         {.kind = insert::lattice_kind::simple_cubic, .gap = 1e-9});
    CHECK(sim.size() == 20 * 20 * 20);
    CHECK(packing_in(sim, box).fraction() == pebble::test::relative(std::numbers::pi / 6, 1e-6));
  }
  {  // A size range: sites spaced for the largest, so no two touch; a limit stops the fill.
    simulation<test::bundle<>> sim(m.mats);
    insert::random_stream random(2);
    const auto report = insert::lattice_fill(sim, box, size_distribution::uniform(1e-3, 2e-3),
                                             m.glass, random, {.limit = 500});
    CHECK(report.placed == 500);
    CHECK(report.complete);
    CHECK(test::smallest_element_gap(sim) > 0);
  }
}

TEST_CASE("clumps on a lattice at random orientations never touch") {
  const test::glass_and_wall m;
  simulation<test::shaped<shape::clump>> sim(m.mats);
  insert::random_stream random(4);
  const shape::clump pair("pair", {{{0, 0, 0}, 1e-3}, {{1.2e-3, 0, 0}, 0.6e-3}});
  const insert::clump_sizes<shape::clump> sizes{pair, size_distribution::single(2e-3)};
  insert::lattice_fill(sim, insert::box_region{{0, 0, 0}, {0.02, 0.02, 0.02}}, sizes, m.glass,
                       random);
  CHECK(sim.size() > 100);
  CHECK(test::smallest_element_gap(sim) > 0);
}
