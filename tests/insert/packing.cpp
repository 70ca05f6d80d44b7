// Packing fraction and void ratio in a region on constructed states: a simple cubic lattice of
// spheres (phi = pi/6 in any box of whole cells, cut through the spheres or not), a sphere cut
// in half by a box face, spheres in a cylinder (e = V_cylinder / V_spheres - 1), and clumps whose
// union volumes count once, whole or cut.
#include <pebble/clumps.hpp>
#include <pebble/insert/regions.hpp>
#include <pebble/observe/packing.hpp>
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <support/bundle.hpp>
#include <support/scenes.hpp>

using namespace pebble;

TEST_CASE("a simple cubic lattice has phi = pi/6 in boxes of whole cells, cut or not") {
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  const double r = 1e-3, a = 2 * r;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) sim.add(shape::sphere{r}, m.glass, vec3(i, j, k) * a);
  // Cells centred on the spheres (faces between them, no sphere cut) ...
  const auto whole =
      packing_in(sim, insert::box_region{vec3::Constant(1.5 * a), vec3::Constant(6.5 * a)});
  CHECK(whole.fraction() == doctest::Approx(std::numbers::pi / 6).epsilon(1e-12));
  CHECK(whole.bodies == 125);  // the spheres touching the faces from outside count nothing
  // ... and cells with the spheres' centres at their corners (every sphere cut into eighths,
  // quarters or halves).
  const auto cut =
      packing_in(sim, insert::box_region{vec3::Constant(2 * a), vec3::Constant(7 * a)});
  CHECK(cut.fraction() == doctest::Approx(std::numbers::pi / 6).epsilon(2e-3));
  CHECK(cut.void_ratio() == doctest::Approx(6 / std::numbers::pi - 1).epsilon(5e-3));
  CHECK(cut.bodies == 216);  // 6^3 centres on or inside the box
}

TEST_CASE("a sphere cut through its centre counts half; spheres in a cylinder give e") {
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  const double r = 2e-3;
  sim.add(shape::sphere{r}, m.glass, {0, 0, 0});
  const auto half = packing_in(sim, insert::box_region{{0, -1, -1}, {1, 1, 1}});
  CHECK(half.solid_volume == doctest::Approx(0.5 * 4.0 / 3.0 * std::numbers::pi * r * r * r)
                                 .epsilon(1e-12));  // the lattice is symmetric about the centre
  const auto offset = packing_in(sim, insert::box_region{{0.7 * r, -1, -1}, {1, 1, 1}});
  // The cap beyond x = 0.7 r: pi h^2 (3r - h) / 3 with h = 0.3 r.
  const double h = 0.3 * r, cap = std::numbers::pi * h * h * (3 * r - h) / 3;
  CHECK(offset.solid_volume == doctest::Approx(cap).epsilon(0.05));

  simulation<test::bundle<>> cell(m.mats);
  for (int k = 0; k < 5; ++k) cell.add(shape::sphere{r}, m.glass, {0, 0, (2 * k + 1) * r});
  const insert::cylinder_region interior{{0, 0, 0}, {0, 0, 1}, 1.5 * r, 10 * r};
  const auto e = packing_in(cell, interior);
  const double solids = 5 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  CHECK(e.void_ratio() ==
        doctest::Approx(std::numbers::pi * 2.25 * r * r * 10 * r / solids - 1).epsilon(1e-12));
}

TEST_CASE("clumps count their union volume once, whole or cut") {
  const test::glass_and_wall m;
  simulation<test::shaped<shape::clump>> sim(m.mats);
  const shape::clump pair("pair", {{{-0.5e-3, 0, 0}, 1e-3}, {{0.5e-3, 0, 0}, 1e-3}});
  sim.add(pair, m.glass, {0, 0, 0}, Eigen::Quaterniond::Identity());
  sim.add(pair, m.glass, {5e-3, 0, 0}, Eigen::Quaterniond::Identity());
  const auto all = packing_in(sim, insert::box_region{vec3::Constant(-0.01), vec3::Constant(0.01)});
  CHECK(all.solid_volume == doctest::Approx(2 * pair.volume()).epsilon(1e-12));
  // The plane x = 0 halves the first pair (symmetric about it) and leaves the second whole.
  const auto cut = packing_in(sim, insert::box_region{{0, -0.01, -0.01}, {0.01, 0.01, 0.01}});
  CHECK(cut.solid_volume == doctest::Approx(1.5 * pair.volume()).epsilon(2e-3));
  CHECK(cut.bodies == 2);
}
