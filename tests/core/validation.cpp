// Bad input is refused at the API boundary with a message naming the parameter, the value and
// the allowed range; a run that blows up stops naming the particle and the step.
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <limits>
#include <string>
#include <support/approx.hpp>
#include <support/errors.hpp>
#include <support/scenes.hpp>

namespace {

using namespace pebble;

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinite = std::numeric_limits<double>::infinity();

using plane_config = test::bundle<>;
using hookean_config = test::bundle<contact::hookean>;

using test::contains;
using test::message_of;

}  // namespace

TEST_CASE("materials: density, moduli and Poisson ratio are checked") {
  materials mats;
  CHECK(contains(
      message_of([&] { mats.add({.density = 0, .shear_modulus = 1e7, .poisson_ratio = 0.3}); }),
      "material #0.density = 0 is outside the allowed range (0, inf)"));
  CHECK(contains(
      message_of([&] { mats.add({.density = -5, .shear_modulus = 1e7, .poisson_ratio = 0.3}); }),
      "density = -5"));
  CHECK(contains(message_of([&] {
                   mats.add({.density = not_a_number, .shear_modulus = 1e7, .poisson_ratio = 0.3});
                 }),
                 "density = nan"));
  CHECK(contains(
      message_of([&] { mats.add({.density = 1000, .shear_modulus = -1, .poisson_ratio = 0.3}); }),
      "shear_modulus = -1 is outside the allowed range (0, inf]"));
  CHECK(contains(
      message_of([&] { mats.add({.density = 1000, .young_modulus = 0, .poisson_ratio = 0.3}); }),
      "young_modulus = 0"));
  CHECK(contains(
      message_of([&] { mats.add({.density = 1000, .shear_modulus = 1e7, .poisson_ratio = 0.5}); }),
      "poisson_ratio = 0.5 is outside the allowed range (-1, 0.5)"));
  CHECK(contains(
      message_of([&] { mats.add({.density = 1000, .shear_modulus = 1e7, .poisson_ratio = -1}); }),
      "poisson_ratio = -1"));
  CHECK(contains(message_of([&] { mats.add({.density = 1000, .poisson_ratio = 0.3}); }),
                 "give exactly one of young_modulus and shear_modulus"));
  CHECK(contains(
      message_of([&] {
        mats.add(
            {.density = 1000, .young_modulus = 1e7, .shear_modulus = 4e6, .poisson_ratio = 0.3});
      }),
      "give exactly one"));
  CHECK(mats.size() == 0);  // nothing half-added
  const auto a = mats.add({.density = 1000, .young_modulus = 2.6e7, .poisson_ratio = 0.3});
  CHECK(mats[a].shear_modulus == doctest::Approx(1e7));
}

TEST_CASE("pair parameters: restitution in [0, 1], non-negative frictions, known materials") {
  materials mats;
  const auto a = mats.add({.density = 1000, .shear_modulus = 1e7, .poisson_ratio = 0.3});
  CHECK_NOTHROW(mats.pair(a, a, {.restitution = 0}));  // fully plastic
  CHECK(contains(message_of([&] { mats.pair(a, a, {.restitution = -0.1}); }),
                 "restitution = -0.1 is outside the allowed range [0, 1]"));
  CHECK(contains(message_of([&] { mats.pair(a, a, {.restitution = 1.2}); }), "restitution = 1.2"));
  CHECK(contains(message_of([&] { mats.pair(a, a, {.restitution = 0.5, .friction = -0.1}); }),
                 "friction = -0.1 is outside the allowed range [0, inf)"));
  CHECK(contains(
      message_of([&] { mats.pair(a, a, {.restitution = 0.5, .rolling_friction = not_a_number}); }),
      "rolling_friction = nan"));
  CHECK(contains(message_of([&] { mats.pair(a, material_id{3}, {.restitution = 0.5}); }),
                 "second material id = 3 is outside the allowed range [0, 1)"));
}

TEST_CASE("effective moduli and damping follow docs/physics/contact.md") {
  materials mats;
  const auto a = mats.add({.density = 1000, .young_modulus = 1e8, .poisson_ratio = 0.25});
  const auto b = mats.add({.density = 1000, .young_modulus = 3e8, .poisson_ratio = 0.4});
  const auto rigid = mats.add_rigid();
  const auto also_rigid =
      mats.add({.density = 1000, .young_modulus = infinite, .poisson_ratio = 0.3});
  CHECK(mats[rigid].rigid());
  const pair_parameters p{.restitution = 0.5};
  const contact::hertz_mindlin law;
  const auto ab = law.derive(mats[a], mats[b], p);
  CHECK(ab.effective_young == doctest::Approx(1 / ((1 - 0.0625) / 1e8 + (1 - 0.16) / 3e8)));
  CHECK(ab.effective_shear == doctest::Approx(1 / (2 * 1.75 * 1.25 / 1e8 + 2 * 1.6 * 1.4 / 3e8)));
  CHECK(law.derive(mats[a], mats[rigid], p).effective_young == doctest::Approx(1e8 / (1 - 0.0625)));
  CHECK(law.derive(mats[a], mats[also_rigid], p).effective_young ==
        law.derive(mats[a], mats[rigid], p).effective_young);
  const auto elastic = law.derive(mats[a], mats[a], {.restitution = 1});
  CHECK(elastic.normal_damping == 0.0);
  CHECK(elastic.tangential_damping == 0.0);
  const double beta = std::log(0.5) / std::sqrt(std::log(0.5) * std::log(0.5) + M_PI * M_PI);
  CHECK(ab.tangential_damping == doctest::Approx(-2 * std::sqrt(5.0 / 6) * beta));
  // The literal EDEM rule uses beta for the normal dashpot too; the achieved rule needs more
  // damping, the clamp having raised the rebound.
  const auto edem = contact::hertz_mindlin{.damping = contact::damping_rule::edem_formula}.derive(
      mats[a], mats[b], p);
  CHECK(edem.normal_damping == doctest::Approx(-2 * std::sqrt(5.0 / 6) * beta));
  CHECK(ab.normal_damping > 1.1 * edem.normal_damping);
  CHECK(law.derive(mats[a], mats[b], {.restitution = 0}).plastic);
  CHECK_FALSE(edem.plastic);
}

TEST_CASE("a damping rule outside the enumeration is refused, naming the law") {
  const test::glass_and_wall m;
  const auto bad = static_cast<contact::damping_rule>(7);
  CHECK(contains(message_of([&] { simulation<plane_config> sim(m.mats, {.damping = bad}); }),
                 "contact::hertz_mindlin.damping = 7 is not a damping_rule"));
  CHECK(contains(message_of([&] {
                   simulation<hookean_config> sim(
                       m.mats, contact::hookean{.normal_stiffness = 1e5, .damping = bad});
                 }),
                 "contact::hookean.damping = 7 is not a damping_rule"));
}

TEST_CASE("a rigid material is for walls only") {
  materials mats;
  const auto glass = mats.add({.density = 2500, .young_modulus = 6e10, .poisson_ratio = 0.25});
  const auto rigid = mats.add_rigid();
  mats.pair(glass, glass, {.restitution = 0.5});
  mats.pair(glass, rigid, {.restitution = 0.5});
  simulation<plane_config> sim(mats);
  CHECK(contains(message_of([&] { sim.add(shape::sphere{1e-3}, rigid, vec3::Zero()); }),
                 "is rigid (infinite modulus); only walls may be rigid"));
  CHECK_NOTHROW(sim.add_wall(wall::plane{{0, 0, -1}, {0, 0, 1}}, rigid));
}

TEST_CASE("particles: radius, state, material and walls are checked") {
  test::glass_and_wall m;
  simulation<plane_config> sim(m.mats);
  CHECK(contains(message_of([&] { sim.add(shape::sphere{0}, m.glass, vec3::Zero()); }),
                 "add: particle #0 sphere.radius = 0 is outside the allowed range (0, inf)"));
  CHECK(contains(message_of([&] { sim.add(shape::sphere{-1e-3}, m.glass, vec3::Zero()); }),
                 "radius = -0.001"));
  CHECK(contains(message_of([&] { sim.add(shape::sphere{infinite}, m.glass, vec3::Zero()); }),
                 "radius = inf"));
  CHECK(
      contains(message_of([&] { sim.add(shape::sphere{0.01}, m.glass, vec3(0, not_a_number, 0)); }),
               "add: particle #0 position = (0, nan, 0) must have finite components"));
  CHECK(contains(message_of([&] {
                   sim.add(shape::sphere{0.01}, m.glass, vec3::Zero(), vec3(infinite, 0, 0));
                 }),
                 "velocity = (inf, 0, 0)"));
  CHECK(contains(message_of([&] {
                   sim.add(shape::sphere{0.01}, m.glass, vec3::Zero(), vec3::Zero(),
                           vec3(0, 0, not_a_number));
                 }),
                 "angular_velocity"));
  CHECK(contains(message_of([&] { sim.add(shape::sphere{0.01}, m.rigid, vec3::Zero()); }),
                 "is rigid (infinite modulus); only walls may be rigid"));
  CHECK(contains(message_of([&] { sim.add(shape::sphere{0.01}, material_id{9}, vec3::Zero()); }),
                 "material id = 9 is outside the allowed range [0, 3)"));
  CHECK(contains(message_of([&] { sim.add(shape::sphere{0.01}, m.steel, vec3::Zero()); }),
                 "no pair parameters for material #1 with material #1"));

  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 2}}, m.steel);
  CHECK(sim.wall(wall_id<wall::plane>{0}).normal == vec3::UnitZ());  // normalised
  // Overlapping a wall by up to the run's overlap limit (half the radius by default) is
  // allowed (a deep contact); beyond it the first step would stop, so add refuses it.
  CHECK_NOTHROW(sim.add(shape::sphere{0.01}, m.glass, vec3(0, 0, 0.0051)));
  CHECK(contains(message_of([&] { sim.add(shape::sphere{0.01}, m.glass, vec3(0, 0, 0.004)); }),
                 "overlaps plane wall #0 by 0.006 m, more than the overlap limit 0.5 times its "
                 "radius 0.01; allowed overlap range [0, 0.005]"));
  {
    simulation<plane_config> deep(m.mats);  // the limit set for the run is the one add applies
    deep.overlap_limit(1.0);
    deep.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, m.steel);
    CHECK_NOTHROW(deep.add(shape::sphere{0.01}, m.glass, vec3(0.1, 0, 0.001)));
    CHECK(contains(message_of([&] { deep.add(shape::sphere{0.01}, m.glass, vec3(0, 0, -0.002)); }),
                   "by 0.012 m, more than the overlap limit 1 times its radius 0.01"));
  }
  CHECK(contains(message_of([&] {
                   sim.add_wall(wall::plane{{0, 0, 0.5}, {0, 0, 1}}, m.steel);
                 }),
                 "add_wall: particle #0"));
  CHECK(contains(message_of([&] {
                   sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 0}}, m.steel);
                 }),
                 "add_wall: plane #1.normal has length 0; allowed range (0, inf)"));
  CHECK(contains(message_of([&] {
                   sim.add_wall(wall::plane{{0, 0, 0}, {0, not_a_number, 1}}, m.steel);
                 }),
                 "normal = (0, nan, 1)"));
  CHECK(sim.size() == 1);
}

TEST_CASE("time step, skin, gravity, run duration and observer interval are checked") {
  test::glass_and_wall m;
  simulation<plane_config> sim(m.mats);
  sim.add(shape::sphere{0.005}, m.glass, vec3::Zero());
  CHECK(contains(message_of([&] { sim.step(); }), "time_step is not set"));
  CHECK(contains(message_of([&] { sim.time_step(0); }),
                 "time_step = 0 is outside the allowed range (0, inf)"));
  CHECK(contains(message_of([&] { sim.time_step(-1e-6); }), "time_step = -1e-06"));
  CHECK(contains(message_of([&] { sim.time_step(not_a_number); }), "time_step = nan"));
  CHECK(contains(message_of([&] { sim.time_step(infinite); }), "time_step = inf"));
  CHECK(contains(message_of([&] { sim.skin(0); }), "skin = 0"));
  CHECK(contains(message_of([&] { sim.gravity(vec3(0, 0, not_a_number)); }), "gravity"));
  CHECK(contains(message_of([&] { sim.overlap_limit(0); }),
                 "overlap_limit = 0 is outside the allowed range (0, 2]"));
  sim.time_step(1e-6);
  CHECK(contains(message_of([&] { sim.run(-1); }), "run: duration = -1"));
  CHECK(contains(message_of([&] { every(0, [](const auto&) {}); }), "every: interval = 0"));
  CHECK(contains(message_of([&] { sim.set_velocity({0}, vec3(not_a_number, 0, 0)); }),
                 "set_velocity: particle #0"));
  CHECK(contains(message_of([&] { sim.set_velocity({3}, vec3::Zero()); }),
                 "particle index 3 is outside the allowed range [0, 1)"));
}

TEST_CASE("the Hookean law needs exactly one stiffness source") {
  test::glass_and_wall m;
  CHECK(contains(
      message_of([&] { simulation<hookean_config> sim(m.mats); }),
      "contact::hookean: normal_stiffness = 0, design_speed = 0; exactly one must be set"));
  CHECK(contains(message_of([&] {
                   simulation<hookean_config> sim(m.mats,
                                                  {.normal_stiffness = 1e5, .design_speed = 1});
                 }),
                 "exactly one must be set"));
  CHECK(contains(
      message_of([&] { simulation<hookean_config> sim(m.mats, {.normal_stiffness = -1e5}); }),
      "normal_stiffness = -100000"));
  CHECK(contains(message_of([&] {
                   simulation<hookean_config> sim(
                       m.mats, {.normal_stiffness = 1e5, .tangential_stiffness_ratio = 0});
                 }),
                 "tangential_stiffness_ratio = 0"));
}

TEST_CASE("a time step above 0.3 of the Rayleigh time draws a warning, a smaller one does not") {
  test::glass_and_wall m;
  simulation<plane_config> sim(m.mats);
  sim.add(shape::sphere{0.005}, m.glass, vec3::Zero());
  std::vector<std::string> warnings;
  sim.on_warning([&](const std::string& w) { warnings.push_back(w); });
  sim.time_step(0.25 * sim.rayleigh_time_step());
  sim.step();
  CHECK(warnings.empty());
  sim.time_step(0.35 * sim.rayleigh_time_step());
  sim.step();
  REQUIRE(warnings.size() == 1);
  CHECK(contains(warnings[0], "is 0.35 of the Rayleigh time"));
}

TEST_CASE("a run that blows up stops naming the particle and the step") {
  test::glass_and_wall m;
  SUBCASE("runaway overlap: a step far too large for the stiffness") {
    simulation<plane_config> sim(m.mats);
    sim.add(shape::sphere{0.005}, m.glass, {0, 0, 0.0051}, {0, 0, -30});
    sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, m.steel);
    sim.on_warning([](const std::string&) {});
    sim.time_step(2e-4);
    const std::string what = message_of<simulation_error>([&] { sim.run(0.1); });
    CHECK(contains(what, "runaway overlap at step"));
    CHECK(contains(what, "particle #0 overlaps a wall"));
  }
  SUBCASE("non-finite state") {
    simulation<plane_config> sim(m.mats);
    sim.add(shape::sphere{0.005}, m.glass, {0, 0, 1});
    sim.add(shape::sphere{0.005}, m.glass, {1, 0, 1}, {0, 0, 1e308});
    sim.on_warning([](const std::string&) {});
    sim.time_step(1e3);
    const std::string what = message_of<simulation_error>([&] { sim.step(); });
    CHECK(contains(what, "the state of particle #1 became non-finite at step 1"));
  }
  SUBCASE("coincident centres") {
    simulation<plane_config> sim(m.mats);
    sim.add(shape::sphere{0.005}, m.glass, {0, 0, 1});
    sim.add(shape::sphere{0.004}, m.glass, {0, 0, 1});
    sim.time_step(1e-6);
    CHECK(contains(message_of<simulation_error>([&] { sim.step(); }),
                   "particle #0 overlaps particle #1"));
  }
}
