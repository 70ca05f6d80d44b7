// Defects found by feeding pebble hostile input, each pinned by a test that failed before its
// fix: generators and clumps that accepted impossible shapes, writers that ignored failed
// writes, numbers written and read in the program's locale, an overflow that named nothing, run
// lengths and settings that overflowed or wrapped silently, and energy that grew without bound
// while nothing overlapped deeply.
#include <pebble/clumps.hpp>
#include <pebble/io/clump_file.hpp>
#include <pebble/io/series_writer.hpp>
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <locale>
#include <sstream>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <support/errors.hpp>
#include <support/packed_box.hpp>
#include <support/scenes.hpp>

using namespace pebble;
namespace gen = shape::generate;
using test::contains;
using test::message_of;

namespace {

/// A locale that writes 1234.5 as "1.234,5", as de_DE does (built here: a fresh machine may
/// have no German locale installed).
struct comma_decimal : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

/// Sets the global locale for one scope.
struct global_locale {
  std::locale before;
  explicit global_locale(const std::locale& l) : before(std::locale::global(l)) {}
  ~global_locale() { std::locale::global(before); }
};

std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("generators refuse what has no shape instead of building it") {
  // An empty profile was dereferenced (a crash).
  CHECK(contains(message_of([] { gen::inscribe("x", gen::profile{}, 3); }),
                 "inscribe 'x': profile of 0 points; allowed range [3, inf)"));
  CHECK(contains(message_of([] {
                   gen::inscribe("x", gen::profile{{{0, 0}, {1, 1}, {0.5, 0}}}, 3);
                 }),
                 "profile point #2 z = 0.5 is below the point before it"));
  CHECK(contains(message_of([] {
                   gen::inscribe("x", gen::profile{{{0, 0}, {1, 1}, {2, 1}}}, 3);
                 }),
                 "both ends must lie on the axis"));
  // pair(d, 0.5) built a particle 1.5 d long; a negative diameter was reported as a radius.
  CHECK(contains(message_of([] { gen::pair("p", 1e-3, 0.5); }),
                 "pair 'p': aspect = 0.5 is outside the allowed range [1, 2]"));
  CHECK(contains(message_of([] { gen::pair("p", -1e-3, 1.5); }),
                 "pair 'p': diameter = -0.001 is outside the allowed range (0, inf)"));
  CHECK(contains(message_of([] { gen::cylinder(0, 2); }), "cylinder profile: diameter = 0"));
  CHECK(contains(message_of([] { gen::spheroid(1e-3, -1e-3); }), "spheroid profile: b = -0.001"));
  CHECK(contains(message_of([] { gen::cone(1e-3, 1e-3, 0); }), "cone profile: r1 = 0"));
}

TEST_CASE("clumps refuse a body that cannot exist") {
  // Radii so small that the volume underflows to zero (it was accepted, with a NaN inertia).
  CHECK(contains(message_of([] {
                   shape::axisymmetric_clump("tiny", {{0, 1e-120}, {1e-120, 1e-120}});
                 }),
                 "axisymmetric_clump 'tiny': volume = 0 is outside the allowed range (0, inf)"));
  const std::vector<shape::element> one{{{0, 0, 0}, 1e-3}};
  shape::mass_properties m{1e-9, vec3::Zero(), mat3::Identity() * 1e-15};
  CHECK_NOTHROW(shape::clump("ok", one, m));
  m.inertia(0, 1) = 0.5e-15;  // not symmetric
  CHECK(contains(message_of([&] { shape::clump("skew", one, m); }),
                 "clump 'skew' supplied inertia is not symmetric"));
  m.inertia = vec3(1e-15, 1e-15, 3e-15).asDiagonal();  // I3 > I1 + I2: no body has it
  CHECK(contains(message_of([&] { shape::clump("impossible", one, m); }),
                 "the largest exceeds the sum of the others, which no body does"));
  m.inertia = vec3(1e-15, 1e-15, 2e-15).asDiagonal();  // a flat disc: the limit, allowed
  CHECK_NOTHROW(shape::clump("disc", one, m));
}

TEST_CASE("writers report a failed write naming the file") {
  if (!std::filesystem::exists("/dev/full")) return;  // Linux's always-full device
  const test::glass_and_wall mats;
  simulation<test::bundle<>> sim(mats.mats);
  sim.add(shape::sphere{1e-3}, mats.glass, vec3::Zero());
  CHECK(contains(message_of<std::runtime_error>([&] { io::csv_writer("/dev/full")(sim); }),
                 "csv_writer: writing /dev/full failed"));
  using sim_type = simulation<test::bundle<>>;
  io::series_writer<sim_type> series(
      "/dev/full", {{"n", [](const sim_type& s) { return static_cast<double>(s.size()); }}});
  CHECK(contains(message_of<std::runtime_error>([&] { series(sim); }),
                 "series_writer: writing /dev/full failed"));
  CHECK(contains(message_of<std::runtime_error>([] {
                   io::write_clump(std::filesystem::path("/dev/full"), gen::santos_particle(2));
                 }),
                 "write_clump: writing /dev/full failed"));
}

TEST_CASE("files are written and read the same in any locale, subnormals included") {
  const auto dir = std::filesystem::temp_directory_path() / "pebble_locale";
  std::filesystem::remove_all(dir);
  const global_locale comma(std::locale(std::locale::classic(), new comma_decimal));
  {  // The global locale really writes commas: the test would not see the defect otherwise.
    std::ostringstream probe;
    probe << 1234.5;
    REQUIRE(probe.str() == "1.234,5");
  }
  // A clump with a subnormal coordinate and digits that need all 17 to round-trip.
  const double subnormal = std::numeric_limits<double>::denorm_min() * 3;
  const std::vector<shape::element> elements{{{subnormal, 0.1, 1.0 / 3}, 1e-3},
                                             {{1e-3, 0, 0}, 0.7e-3}};
  io::write_clump_elements(dir / "c.txt", elements, "locale test");
  const auto back = io::read_clump_elements(dir / "c.txt");
  REQUIRE(back.size() == 2);
  CHECK(back[0].centre.x() == subnormal);
  CHECK(back[0].centre.z() == 1.0 / 3);
  CHECK(back[1].radius == 0.7e-3);
  // The writers' numbers have points and no grouping.
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  sim.add(shape::sphere{1e-3}, m.glass, {1234.5, 0, 0});
  io::particle_writer(dir / "p")(sim);
  CHECK(contains(read_all(dir / "p_000000.csv"), ",1234.5,"));
  io::vtk_writer vtk(dir / "v");
  vtk(sim);
  CHECK(contains(read_all(dir / "v_000000.vtp"), "1234.5 0 0"));
}

TEST_CASE("an overflow names the particle; run lengths and settings that would wrap are refused") {
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  sim.time_step(1e-6);
  // Each component finite, their sum not: the check saw a non-finite state and named nobody.
  sim.add(shape::sphere{1e-3}, m.glass, vec3::Zero());
  sim.add(shape::sphere{1e-3}, m.glass, {1, 0, 0}, {1e308, 1e308, 0});
  CHECK(contains(message_of<simulation_error>([&] { sim.run(1e-5); }),
                 "the velocities overflowed at step 1 (t = 0 s): particle #1 has velocity (1e+308, "
                 "1e+308, 0)"));
  simulation<test::bundle<>> plain(m.mats);
  plain.time_step(1e-6);
  plain.add(shape::sphere{1e-3}, m.glass, vec3::Zero());
  CHECK(contains(message_of([&] { plain.run(1e300); }),
                 "run: duration = 1e+300 s is 1e+306 steps of 1e-06 s; allowed range [0, 4e+18]"));
  CHECK(contains(message_of([&] { plain.run_until([](const auto&) { return false; }, 1e300); }),
                 "run_until: longest = 1e+300 s"));
  CHECK(contains(message_of([&] { plain.sort_interval(-1); }),
                 "sort_interval = -1 steps; allowed range [0, inf)"));
  CHECK(contains(message_of([&] { (void)plain.wall(wall_id<wall::plane>{3}); }),
                 "wall: plane #3 is outside the allowed range [0, 0)"));
}

TEST_CASE("bodies placed deep into each other draw a warning with the speed they would part at") {
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  std::vector<std::string> warnings;
  sim.on_warning([&](const std::string& w) { warnings.push_back(w); });
  const double r = 1e-3;
  sim.add(shape::sphere{r}, m.glass, vec3::Zero());
  sim.add(shape::sphere{r}, m.glass, {2 * r * 0.99, 0, 0});  // 0.02 r deep: 0.04 R*
  sim.time_step(0.1 * sim.rayleigh_time_step());
  sim.step();
  CHECK(warnings.empty());
  sim.add(shape::sphere{r}, m.glass, {0, 2 * r * 0.9, 0});  // 0.2 r deep: 0.4 R*
  sim.step();
  REQUIRE(warnings.size() == 1);
  CAPTURE(warnings[0]);
  CHECK(contains(warnings[0],
                 "1 contacts start deeper than 0.05 of their effective radius; the "
                 "deepest, particle #0 with particle #2, by 0.39999"));
  // The Hertz energy of the overlap, 8/15 E* sqrt(R*) d^(5/2), shared by m* = m / 2.
  const auto& g = m.mats[m.glass];
  const double e_star = g.young_modulus / (2 * (1 - 0.09)), r_star = r / 2, d = 0.2 * r;
  const double mass = 2500 * 4.0 / 3.0 * M_PI * r * r * r;
  const double speed =
      std::sqrt(2 * 8.0 / 15.0 * e_star * std::sqrt(r_star) * std::pow(d, 2.5) / (mass / 2));
  const auto at = warnings[0].find("at about ") + 9;
  CHECK(std::stod(warnings[0].substr(at)) == pebble::test::relative(speed, 0.02));
  sim.step();
  CHECK(warnings.size() == 1);  // once per scene change
}

TEST_CASE("energy that grows without a deep overlap stops the run, naming the particle") {
  const test::glass_and_wall m;
  SUBCASE("viscous rolling past its step limit") {
    // A sphere resting on the floor, spinning: mu_r F_n R*^2 dt / I is about 24 here, so each
    // step multiplies the spin by about -23 (stable below 2); the overlap never deepens.
    materials mats = m.mats;
    mats.pair(m.glass, m.steel, {.restitution = 0.5, .friction = 0.3, .rolling_friction = 1e5});
    simulation<test::bundle<contact::hertz_mindlin, rolling::viscous>> sim(mats);
    sim.add_wall(wall::plane{}, m.steel);
    sim.add(shape::sphere{0.005}, m.glass, {0, 0, 0.005}, vec3::Zero(), {0, 1, 0});
    sim.gravity({0, 0, -9.81});
    sim.time_step(1e-5);
    sim.on_warning([](const std::string&) {});
    const std::string message =
        test::message_of<simulation_error>([&] { sim.run(1000 * sim.time_step()); });
    CHECK(contains(message, "runaway speed at step "));
    CHECK(contains(message, "particle #0"));
    CHECK(contains(message, "rolling model"));
    CHECK(sim.steps() < 20);
  }
  SUBCASE("a stiff Hookean bed at the Rayleigh step under symplectic Euler") {
    // Columns of spheres resting on the floor, with a stiffness (design speed 10 m/s) for which
    // the Rayleigh step is past symplectic Euler's limit: the contacts gain a little energy
    // each step, for thousands of steps, without deepening (before the guard, it ran on).
    simulation<test::bundle<contact::hookean, rolling::none, integrate::symplectic_euler>> sim(
        m.mats, contact::hookean{.design_speed = 10});
    sim.add_wall(wall::plane{}, m.steel);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 5; ++k)
          sim.add(shape::sphere{0.005}, m.glass, {0.0101 * i, 0.0101 * j, 0.005 + 0.00999 * k});
    sim.gravity({0, 0, -9.81});
    sim.on_warning([](const std::string&) {});
    sim.time_step(sim.rayleigh_time_step());
    const std::string message =
        test::message_of<simulation_error>([&] { sim.run(100000 * sim.time_step()); });
    CHECK(contains(message, "runaway speed at step "));
    CHECK(contains(message, "particle #"));
    CHECK(sim.steps() > 1000);  // slow growth, not an overlap at the first steps
  }
}

TEST_CASE("bodies millions of metres apart run: the neighbour grid stays bounded") {
  // The grid's cell counts were converted to int unchecked: 5e6 m / 2 mm cells overflowed
  // (undefined behaviour; std::length_error in a release build).
  const test::glass_and_wall m;
  for (const double apart : {5e6, 1e300}) {
    simulation<test::bundle<>> sim(m.mats);
    sim.add(shape::sphere{0.0005}, m.glass, {0, 0, 0}, {1, 0, 0});
    sim.add(shape::sphere{0.0005}, m.glass, {apart, 0, 0}, {-1, 0, 0});
    sim.add(shape::sphere{0.0005}, m.glass, {0.0015, 0, 0});  // hit by the first
    sim.time_step(1e-6);
    sim.run(2000 * sim.time_step());
    INFO("apart = ", apart);
    CHECK(sim.velocity({2}).x() > 0.5);  // the collision was found
    CHECK(sim.position({1}).x() == doctest::Approx(apart - 2000 * 1e-6));
  }
}
