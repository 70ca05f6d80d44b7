// Packing fraction and void ratio in a region on constructed states: a simple cubic lattice of
// spheres (phi = pi/6 in any box of whole cells, cut through the spheres or not), a sphere cut
// in half by a box face, spheres in a cylinder (e = V_cylinder / V_spheres - 1), and clumps whose
// union volumes count once, whole or cut; and the solid fraction by point sampling, which sees
// only the geometry, on the same lattice and on clumps of either mass model.
#include <pebble/clumps.hpp>
#include <pebble/insert/regions.hpp>
#include <pebble/io/series_writer.hpp>
#include <pebble/observe/packing.hpp>
#include <pebble/observe/solid_fraction.hpp>
#include <pebble/pebble.hpp>
#include <pebble/shape/summed_spheres.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <support/csv_read.hpp>
#include <support/scenes.hpp>

using namespace pebble;
using pebble::test::relative;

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
  CHECK(whole.fraction() == relative(std::numbers::pi / 6, 1e-12));
  CHECK(whole.bodies == 125);  // the spheres touching the faces from outside count nothing
  // ... and cells with the spheres' centres at their corners (every sphere cut into eighths,
  // quarters or halves).
  const auto cut =
      packing_in(sim, insert::box_region{vec3::Constant(2 * a), vec3::Constant(7 * a)});
  CHECK(cut.fraction() == relative(std::numbers::pi / 6, 2e-3));
  CHECK(cut.void_ratio() == relative(6 / std::numbers::pi - 1, 5e-3));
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
  // The cap beyond x = 0.7 r: pi h^2 (3r - h) / 3 with h = 0.3 r, 6 % of the sphere. The
  // lattice (8 points per radius) resolves so thin a cap to 2 % of the body's volume.
  const double h = 0.3 * r, cap = std::numbers::pi * h * h * (3 * r - h) / 3,
               sphere = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  CHECK(std::abs(offset.solid_volume - cap) < 0.02 * sphere);
  CHECK(offset.solid_volume > 0);

  simulation<test::bundle<>> cell(m.mats);
  for (int k = 0; k < 5; ++k) cell.add(shape::sphere{r}, m.glass, {0, 0, (2 * k + 1) * r});
  const insert::cylinder_region interior{{0, 0, 0}, {0, 0, 1}, 1.5 * r, 10 * r};
  const auto e = packing_in(cell, interior);
  const double solids = 5 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  CHECK(e.void_ratio() == relative(std::numbers::pi * 2.25 * r * r * 10 * r / solids - 1, 1e-12));
}

TEST_CASE("clumps count their union volume once, whole or cut") {
  const test::glass_and_wall m;
  simulation<test::shaped<shape::clump>> sim(m.mats);
  const shape::clump pair("pair", {{{-0.5e-3, 0, 0}, 1e-3}, {{0.5e-3, 0, 0}, 1e-3}});
  sim.add(pair, m.glass, {0, 0, 0}, Eigen::Quaterniond::Identity());
  sim.add(pair, m.glass, {5e-3, 0, 0}, Eigen::Quaterniond::Identity());
  const auto all = packing_in(sim, insert::box_region{vec3::Constant(-0.01), vec3::Constant(0.01)});
  CHECK(all.solid_volume == relative(2 * pair.volume(), 1e-12));
  // The plane x = 0 halves the first pair (symmetric about it) and leaves the second whole.
  const auto cut = packing_in(sim, insert::box_region{{0, -0.01, -0.01}, {0.01, 0.01, 0.01}});
  CHECK(cut.solid_volume == relative(1.5 * pair.volume(), 2e-3));
  CHECK(cut.bodies == 2);
}

TEST_CASE("the core packing fraction of a clump bed, and a packing series written over time") {
  const test::glass_and_wall m;
  simulation<test::shaped<shape::clump>> sim(m.mats);
  const shape::clump pair("pair", {{{-0.5e-3, 0, 0}, 1e-3}, {{0.5e-3, 0, 0}, 1e-3}});
  // Clumps on a 3 mm grid filling [0, 30 mm]^2 x [0, 30 mm]: the core [6, 24]^2 x [6, h - 6]
  // holds the centres 7.5, 10.5, ..., 22.5 mm (6 per axis below the surface margin).
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k)
        sim.add(pair, m.glass, vec3(1.5e-3 + 3e-3 * i, 1.5e-3 + 3e-3 * j, 1.5e-3 + 3e-3 * k),
                Eigen::Quaterniond::Identity());
  const core_packing core = core_packing_fraction(sim, 0.03, 0.006);
  // The 95th percentile of the centre heights is the top layer, 28.5 mm: the core spans
  // z in (6, 22.5) mm, its centres 7.5 ... 19.5 mm (5 layers) and 6 x 6 columns.
  CHECK(core.surface == doctest::Approx(0.0285));
  CHECK(core.fraction ==
        doctest::Approx(6 * 6 * 5 * pair.volume() / (0.018 * 0.018 * (0.0285 - 0.012)))
            .epsilon(1e-12));

  const auto file = std::filesystem::temp_directory_path() / "pebble_packing_series.csv";
  using sim_type = decltype(sim);
  io::series_writer<sim_type> series(
      file, {{"phi",
              [](const sim_type& s) {
                return packing_in(s, insert::box_region{{0, 0, 0}, {0.03, 0.03, 0.03}}).fraction();
              }},
             {"bodies", [](const sim_type& s) { return static_cast<double>(s.size()); }}});
  series(sim);
  const auto table = test::read_csv(file);
  REQUIRE(table.rows.size() == 1);
  CHECK(table.column("phi")[0] == doctest::Approx(1000 * pair.volume() / 2.7e-5));
  CHECK(table.column("bodies")[0] == 1000);
}

TEST_CASE("point sampling: spheres at random places, and the geometry whatever the mass model") {
  // 6^3 spheres of radius 0.8 r, each at a random place within 0.2 r of a lattice site of
  // spacing 2 r (so that none overlap), all inside the regions: phi = N V / V_region exactly.
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  const double r = 1e-3, a = 2 * r, radius = 0.8 * r;
  insert::random_stream random(7);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) {
        const vec3 jitter(random.uniform(-0.2, 0.2), random.uniform(-0.2, 0.2),
                          random.uniform(-0.2, 0.2));
        sim.add(shape::sphere{radius}, m.glass, vec3(i, j, k) * a + r * jitter);
      }
  const double solids = 216 * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  const insert::box_region box{vec3::Constant(-a), vec3::Constant(6 * a)};
  const point_fraction f = solid_fraction_by_points(sim, box, a / 20);
  CHECK(f.points == 140 * 140 * 140);
  CHECK(f.fraction() == relative(solids / box.volume(), 2e-3));
  // A region that is not a box: only the points it holds count.
  const insert::cylinder_region round{{2.5 * a, 2.5 * a, -a}, {0, 0, 1}, 5 * a, 7 * a};
  const point_fraction in_round = solid_fraction_by_points(sim, round, a / 20);
  CHECK(static_cast<double>(in_round.points) == relative(std::numbers::pi * 100 * 100 * 140, 2e-3));
  CHECK(in_round.fraction() == relative(solids / round.volume(), 2e-3));

  // Two bodies of the same overlapping pair, one with Favier's summed mass: the packing measure
  // counts the summed one heavier by the lens, the point sampling sees the same solid.
  const std::vector<shape::element> pair{{{0, 0, -0.6 * r}, r}, {{0, 0, 0.6 * r}, r}};
  const shape::clump exact("pair", pair), summed("pair", pair, shape::summed_spheres(pair));
  simulation<test::shaped<shape::clump>> one(m.mats), other(m.mats);
  one.add(exact, m.glass, vec3::Zero(), Eigen::Quaterniond::Identity());
  other.add(summed, m.glass, vec3::Zero(), Eigen::Quaterniond::Identity());
  const insert::box_region around{vec3::Constant(-2 * r), vec3::Constant(2 * r)};
  CHECK(packing_in(other, around).solid_volume / packing_in(one, around).solid_volume ==
        relative(summed.volume() / exact.volume(), 1e-12));
  CHECK(summed.volume() / exact.volume() > 1.05);
  const double grid = r / 25, exact_fraction = exact.volume() / around.volume();
  // One body at one place on the grid: a few per mille.
  CHECK(solid_fraction_by_points(one, around, grid).fraction() == relative(exact_fraction, 1e-2));
  CHECK(solid_fraction_by_points(other, around, grid).solid ==
        solid_fraction_by_points(one, around, grid).solid);
}
