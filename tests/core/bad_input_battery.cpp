// The standing guard against bad input: a table of distinct bad inputs across the public API,
// each of which must be refused with invalid_parameter whose message names the parameter, the
// value given and the allowed range (or, where there is no range, what is allowed). A new
// parameter gets its rows here; a message that loses its parameter, value or range fails.
#include <pebble/clumps.hpp>
#include <pebble/insert/fill.hpp>
#include <pebble/insert/regions.hpp>
#include <pebble/insert/removal.hpp>
#include <pebble/insert/size_distribution.hpp>
#include <pebble/insert/stream.hpp>
#include <pebble/io/checkpoints.hpp>
#include <pebble/io/clump_file.hpp>
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <support/bundle.hpp>
#include <support/errors.hpp>
#include <support/scenes.hpp>
#include <vector>

namespace {

using namespace pebble;
namespace gen = shape::generate;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

struct bad_input {
  const char* what;
  std::function<void()> call;
  std::vector<std::string> message_names;  ///< parameter, value, range (or what is allowed)
};

using wall_config = test::bundle<contact::hertz_mindlin, rolling::none, integrate::velocity_verlet,
                                 false, shape::sphere>;
struct all_walls : wall_config {
  using walls = pebble::walls<wall::plane, wall::cylinder, wall::disc, wall::frustum,
                              wall::rectangle, wall::polygon>;
};
using hookean_config = test::bundle<contact::hookean>;

const material params{.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3};

std::vector<bad_input> battery() {
  const test::glass_and_wall m;
  const auto scene = [m] {
    simulation<all_walls> sim(m.mats);
    sim.add(shape::sphere{0.005}, m.glass, {0, 0, 0.1});
    sim.time_step(1e-5);
    return sim;
  };
  const auto add_wall = [scene, m](auto w) {
    return [scene, m, w] {
      auto sim = scene();
      sim.add_wall(w, m.steel);
    };
  };
  const auto material_with = [](material x) { return [x] { materials().add(x); }; };
  const auto pair_with = [](pair_parameters p) {
    return [p] {
      materials mats;
      const auto a = mats.add(params);
      mats.pair(a, a, p);
    };
  };
  const auto run_with = [scene](auto&& f) {
    return [scene, f] {
      auto sim = scene();
      f(sim);
    };
  };
  const auto wall_motion = [scene, m](wall::motion mo) {
    return [scene, m, mo] {
      auto sim = scene();
      const auto id = sim.add_wall(wall::plane{}, m.steel);
      sim.set_wall_motion(id, mo);
    };
  };
  const auto servo = [scene, m](wall::servo s) {
    return [scene, m, s] {
      auto sim = scene();
      const auto id = sim.add_wall(wall::plane{}, m.steel);
      sim.set_wall_servo(id, s);
    };
  };
  const auto sizes = [](auto&& f) { return [f] { (void)f(); }; };

  return {
      // materials
      {"density zero",
       material_with({.density = 0, .shear_modulus = 1e7, .poisson_ratio = 0.3}),
       {"density", "= 0", "(0, inf)"}},
      {"density negative",
       material_with({.density = -1, .shear_modulus = 1e7, .poisson_ratio = 0.3}),
       {"density", "= -1", "(0, inf)"}},
      {"density nan",
       material_with({.density = nan, .shear_modulus = 1e7, .poisson_ratio = 0.3}),
       {"density", "nan", "(0, inf)"}},
      {"density inf",
       material_with({.density = inf, .shear_modulus = 1e7, .poisson_ratio = 0.3}),
       {"density", "inf", "(0, inf)"}},
      {"shear modulus negative",
       material_with({.density = 1, .shear_modulus = -1, .poisson_ratio = 0.3}),
       {"shear_modulus", "= -1", "(0, inf]"}},
      {"young modulus zero",
       material_with({.density = 1, .young_modulus = 0, .poisson_ratio = 0.3}),
       {"young_modulus", "= 0", "(0, inf]"}},
      {"young modulus nan",
       material_with({.density = 1, .young_modulus = nan, .poisson_ratio = 0.3}),
       {"young_modulus", "nan", "(0, inf]"}},
      {"poisson 0.5",
       material_with({.density = 1, .shear_modulus = 1e7, .poisson_ratio = 0.5}),
       {"poisson_ratio", "= 0.5", "(-1, 0.5)"}},
      {"poisson -1",
       material_with({.density = 1, .shear_modulus = 1e7, .poisson_ratio = -1}),
       {"poisson_ratio", "= -1", "(-1, 0.5)"}},
      {"poisson nan",
       material_with({.density = 1, .shear_modulus = 1e7, .poisson_ratio = nan}),
       {"poisson_ratio", "nan", "(-1, 0.5)"}},
      {"no modulus",
       material_with({.density = 1, .poisson_ratio = 0.3}),
       {"young_modulus", "shear_modulus", "exactly one"}},
      {"both moduli",
       material_with(
           {.density = 1, .young_modulus = 1e7, .shear_modulus = 4e6, .poisson_ratio = 0.3}),
       {"young_modulus", "shear_modulus", "exactly one"}},
      // pair parameters
      {"restitution above 1",
       pair_with({.restitution = 1.5, .friction = 0.3}),
       {"restitution", "= 1.5", "[0, 1]"}},
      {"restitution negative",
       pair_with({.restitution = -0.1, .friction = 0.3}),
       {"restitution", "= -0.1", "[0, 1]"}},
      {"restitution nan",
       pair_with({.restitution = nan, .friction = 0.3}),
       {"restitution", "nan", "[0, 1]"}},
      {"friction negative",
       pair_with({.restitution = 0.5, .friction = -0.2}),
       {"friction", "= -0.2", "[0, inf)"}},
      {"friction nan",
       pair_with({.restitution = 0.5, .friction = nan}),
       {"friction", "nan", "[0, inf)"}},
      {"rolling friction negative",
       pair_with({.restitution = 0.5, .friction = 0.3, .rolling_friction = -1}),
       {"rolling_friction", "= -1", "[0, inf)"}},
      {"rolling friction length negative",
       pair_with({.restitution = 0.5, .friction = 0.3, .rolling_friction_length = -1e-4}),
       {"rolling_friction_length", "= -0.0001", "[0, inf)"}},
      {"rolling friction both",
       pair_with({.restitution = 0.5,
                  .friction = 0.3,
                  .rolling_friction = 0.1,
                  .rolling_friction_length = 1e-4}),
       {"rolling_friction = 0.1", "rolling_friction_length = 0.0001", "the other 0"}},
      {"pair of an unknown material",
       [] {
         materials mats;
         const auto a = mats.add(params);
         mats.pair(a, material_id{4}, {.restitution = 0.5});
       },
       {"second material", "= 4", "[0, 1)"}},
      // contact laws
      {"hookean with neither stiffness nor speed",
       [m] { simulation<hookean_config> sim(m.mats, contact::hookean{}); },
       {"normal_stiffness = 0", "design_speed = 0", "(0, inf)"}},
      {"hookean negative stiffness",
       [m] { simulation<hookean_config> sim(m.mats, contact::hookean{.normal_stiffness = -5}); },
       {"normal_stiffness", "-5", "(0, inf)"}},
      // simulation settings
      {"time step zero",
       run_with([](auto& s) { s.time_step(0); }),
       {"time_step", "= 0", "(0, inf)"}},
      {"time step negative",
       run_with([](auto& s) { s.time_step(-1e-6); }),
       {"time_step", "-1e-06", "(0, inf)"}},
      {"time step nan",
       run_with([](auto& s) { s.time_step(nan); }),
       {"time_step", "nan", "(0, inf)"}},
      {"time step inf",
       run_with([](auto& s) { s.time_step(inf); }),
       {"time_step", "inf", "(0, inf)"}},
      {"skin zero", run_with([](auto& s) { s.skin(0); }), {"skin", "= 0", "(0, inf)"}},
      {"skin nan", run_with([](auto& s) { s.skin(nan); }), {"skin", "nan", "(0, inf)"}},
      {"overlap limit zero",
       run_with([](auto& s) { s.overlap_limit(0); }),
       {"overlap_limit", "= 0", "(0, 2]"}},
      {"overlap limit above 2",
       run_with([](auto& s) { s.overlap_limit(3); }),
       {"overlap_limit", "= 3", "(0, 2]"}},
      {"runaway factor below 1",
       run_with([](auto& s) { s.runaway_factor(0.5); }),
       {"runaway_factor", "= 0.5", "[1, inf]"}},
      {"runaway factor nan",
       run_with([](auto& s) { s.runaway_factor(nan); }),
       {"runaway_factor", "nan", "[1, inf]"}},
      {"clump file of too many elements",
       [] {
         std::istringstream in("0 0 0 1\n1 0 0 1\n2 0 0 1\n");
         (void)io::parse_clump_elements(in, "clump text", 2);
       },
       {"clump text line 3", "more than 2 elements", "[1, 2]"}},
      {"threads zero", run_with([](auto& s) { s.threads(0); }), {"threads", "0", "[1, 256]"}},
      {"threads 257", run_with([](auto& s) { s.threads(257); }), {"threads", "257", "[1, 256]"}},
      {"sort interval negative",
       run_with([](auto& s) { s.sort_interval(-1); }),
       {"sort_interval", "= -1", "[0, inf)"}},
      {"gravity nan",
       run_with([](auto& s) {
         s.gravity({0, 0, nan});
       }),
       {"gravity", "nan", "finite"}},
      {"gravity inf",
       run_with([](auto& s) {
         s.gravity({inf, 0, 0});
       }),
       {"gravity", "inf", "finite"}},
      {"run negative", run_with([](auto& s) { s.run(-1.0); }), {"duration", "= -1", "[0, inf)"}},
      {"run nan", run_with([](auto& s) { s.run(nan); }), {"duration", "nan", "[0, inf)"}},
      {"run too long",
       run_with([](auto& s) { s.run(1e300); }),
       {"duration", "1e+300", "allowed range"}},
      {"run until longest negative",
       run_with([](auto& s) { s.run_until([](const auto&) { return false; }, -1.0); }),
       {"longest", "= -1", "[0, inf)"}},
      {"hertz contact time speed zero",
       run_with([](auto& s) { (void)s.hertz_contact_time(0); }),
       {"speed", "= 0", "(0, inf)"}},
      {"hertz contact time speed nan",
       run_with([](auto& s) { (void)s.hertz_contact_time(nan); }),
       {"speed", "nan", "(0, inf)"}},
      // particles
      {"sphere radius zero",
       run_with([m](auto& s) {
         s.add(shape::sphere{0}, m.glass, {0, 0, 0.2});
       }),
       {"radius", "= 0", "(0, inf)"}},
      {"sphere radius negative",
       run_with([m](auto& s) {
         s.add(shape::sphere{-0.001}, m.glass, {0, 0, 0.2});
       }),
       {"radius", "= -0.001", "(0, inf)"}},
      {"sphere radius nan",
       run_with([m](auto& s) {
         s.add(shape::sphere{nan}, m.glass, {0, 0, 0.2});
       }),
       {"radius", "nan", "(0, inf)"}},
      {"position nan",
       run_with([m](auto& s) {
         s.add(shape::sphere{0.001}, m.glass, {nan, 0, 0.2});
       }),
       {"position", "nan", "finite"}},
      {"velocity inf",
       run_with([m](auto& s) {
         s.add(shape::sphere{0.001}, m.glass, {0, 0, 0.2}, {inf, 0, 0});
       }),
       {"velocity", "inf", "finite"}},
      {"angular velocity nan",
       run_with([m](auto& s) {
         s.add(shape::sphere{0.001}, m.glass, {0, 0, 0.2}, vec3::Zero(), {0, nan, 0});
       }),
       {"angular_velocity", "nan", "finite"}},
      {"unknown material",
       run_with([](auto& s) {
         s.add(shape::sphere{0.001}, material_id{9}, {0, 0, 0.2});
       }),
       {"material", "9", "[0, 3)"}},
      {"rigid particle material",
       run_with([m](auto& s) {
         s.add(shape::sphere{0.001}, m.rigid, {0, 0, 0.2});
       }),
       {"material #2", "rigid", "only walls"}},
      {"particle id out of range",
       run_with([](auto& s) { (void)s.position(particle_id{5}); }),
       {"particle index", "5", "[0, 1)"}},
      {"removed particle",
       run_with([](auto& s) {
         s.remove(particle_id{0});
         (void)s.position(particle_id{0});
       }),
       {"particle #0", "has been removed", "removed"}},
      {"set velocity nan",
       run_with([](auto& s) {
         s.set_velocity(particle_id{0}, {nan, 0, 0});
       }),
       {"set_velocity", "nan", "finite"}},
      {"set position inf",
       run_with([](auto& s) {
         s.set_position(particle_id{0}, {0, inf, 0});
       }),
       {"set_position", "inf", "finite"}},
      // walls
      {"plane normal zero",
       add_wall(wall::plane{.normal = vec3::Zero()}),
       {"plane #0.normal", "length 0", "(0, inf)"}},
      {"plane point nan",
       add_wall(wall::plane{.point = {nan, 0, 0}}),
       {"plane #0.point", "nan", "finite"}},
      {"cylinder radius zero",
       add_wall(wall::cylinder{.radius = 0, .length = 1}),
       {"cylinder #0.radius", "= 0", "(0, inf)"}},
      {"cylinder length negative",
       add_wall(wall::cylinder{.radius = 1, .length = -1}),
       {"cylinder #0.length", "= -1", "(0, inf)"}},
      {"cylinder axis zero",
       add_wall(wall::cylinder{.axis = vec3::Zero(), .radius = 1, .length = 1}),
       {"cylinder #0.axis", "length 0", "(0, inf)"}},
      {"disc radius zero",
       add_wall(wall::disc{.radius = 0}),
       {"disc #0.radius", "= 0", "(0, inf)"}},
      {"disc inner radius too large",
       add_wall(wall::disc{.radius = 1, .inner_radius = 1}),
       {"disc #0.inner_radius", "= 1", "[0, 1)"}},
      {"disc normal nan",
       add_wall(wall::disc{.normal = {nan, 0, 1}, .radius = 1}),
       {"disc #0.normal", "nan", "finite"}},
      {"frustum length zero",
       add_wall(wall::frustum{.length = 0, .start_radius = 1, .end_radius = 2}),
       {"frustum #0.length", "= 0", "(0, inf)"}},
      {"frustum radii zero",
       add_wall(wall::frustum{.length = 1, .start_radius = 0, .end_radius = 0}),
       {"frustum #0.start_radius + end_radius", "= 0", "(0, inf)"}},
      {"frustum radius negative",
       add_wall(wall::frustum{.length = 1, .start_radius = -1, .end_radius = 1}),
       {"frustum #0.start_radius", "= -1", "[0, inf)"}},
      {"rectangle half length zero",
       add_wall(wall::rectangle{.half_length_u = 0, .half_length_v = 1}),
       {"rectangle #0.half_length_u", "= 0", "(0, inf)"}},
      {"rectangle directions parallel",
       add_wall(
           wall::rectangle{.direction_v = vec3::UnitX(), .half_length_u = 1, .half_length_v = 1}),
       {"rectangle #0", "direction_u and direction_v = 1", "[-1e-09, 1e-09]"}},
      {"polygon of two vertices",
       add_wall(wall::polygon({{0, 0, 0}, {1, 0, 0}})),
       {"polygon #0.vertices", "2 points", "[3, inf)"}},
      {"wall of an unknown material",
       run_with([](auto& s) { s.add_wall(wall::plane{}, material_id{7}); }),
       {"material", "7", "[0, 3)"}},
      {"wall id out of range",
       run_with([](auto& s) { (void)s.wall_force(wall_id<wall::plane>{3}); }),
       {"plane #3", "outside the allowed range", "[0, 0)"}},
      {"wall velocity nan",
       run_with([m](auto& s) {
         const auto id = s.add_wall(wall::plane{}, m.steel);
         s.set_wall_velocity(id, {0, nan, 0});
       }),
       {"set_wall_velocity", "nan", "finite"}},
      {"wall motion axis zero",
       wall_motion({.axis = vec3::Zero(), .angle = wall::steady(1)}),
       {"set_wall_motion: plane #0.axis", "length 0", "(0, inf)"}},
      {"wall motion pivot nan",
       wall_motion({.pivot = {nan, 0, 0}, .angle = wall::steady(1)}),
       {"set_wall_motion: plane #0.pivot", "nan", "finite"}},
      {"servo gain zero",
       servo({.target_force = 1, .gain = 0, .max_speed = 1}),
       {"set_wall_servo: plane #0.gain", "= 0", "(0, inf)"}},
      {"servo max speed negative",
       servo({.target_force = 1, .gain = 1, .max_speed = -1}),
       {"max_speed", "= -1", "(0, inf)"}},
      {"servo target negative",
       servo({.target_force = -1, .gain = 1, .max_speed = 1}),
       {"target_force", "= -1", "[0, inf)"}},
      {"along a zero direction",
       [] { (void)wall::along(vec3::Zero(), wall::steady(1)); },
       {"wall::along: direction", "length 0", "(0, inf)"}},
      {"sinusoid period zero", [] { (void)wall::sinusoid(1, 0); }, {"period", "= 0", "(0, inf)"}},
      {"half sine cycles zero",
       [] { (void)wall::half_sine(1e-4, 0.1, 0); },
       {"cycles", "0", "[1,"}},
      // clump shapes
      {"clump without elements",
       [] { shape::clump("c", {}); },
       {"clump 'c'", "no elements", "at least one"}},
      {"clump element radius zero",
       [] {
         shape::clump("c", {{{0, 0, 0}, 0}});
       },
       {"clump 'c' element #0 radius", "= 0", "(0, inf)"}},
      {"clump element centre nan",
       [] {
         shape::clump("c", {{{nan, 0, 0}, 1}});
       },
       {"clump 'c' element #0 centre", "nan", "finite"}},
      {"clump disconnected",
       [] {
         shape::clump("c", {{{0, 0, 0}, 1}, {{5, 0, 0}, 1}});
       },
       {"clump 'c' element #1", "not connected", "one body"}},
      {"clump tolerance zero",
       [] {
         shape::clump("c", {{{0, 0, 0}, 1}, {{1, 0, 0}, 1}}, 0.0);
       },
       {"tolerance", "= 0", "(0, 0.1]"}},
      {"clump tolerance large",
       [] {
         shape::clump("c", {{{0, 0, 0}, 1}, {{1, 0, 0}, 1}}, 0.5);
       },
       {"tolerance", "= 0.5", "(0, 0.1]"}},
      {"axisymmetric without elements",
       [] { shape::axisymmetric_clump("a", {}); },
       {"axisymmetric_clump 'a'", "no elements", "at least one"}},
      {"axisymmetric radius negative",
       [] {
         shape::axisymmetric_clump("a", {{0, -1}});
       },
       {"axisymmetric_clump 'a' element #0 radius", "= -1", "(0, inf)"}},
      {"axisymmetric gap",
       [] {
         shape::axisymmetric_clump("a", {{0, 1}, {5, 1}});
       },
       {"axisymmetric_clump 'a'", "gap at offset", "overlap or touch"}},
      {"axisymmetric offset inf",
       [] {
         shape::axisymmetric_clump("a", {{inf, 1}});
       },
       {"element #0 offset", "inf", "finite"}},
      // generators
      {"pair aspect below 1",
       [] { (void)gen::pair("p", 0.01, 0.5); },
       {"aspect", "= 0.5", "[1, 2]"}},
      {"pair diameter negative",
       [] { (void)gen::pair("p", -0.01, 1.5); },
       {"diameter", "= -0.01", "(0, inf)"}},
      {"cylinder profile aspect zero",
       [] { (void)gen::cylinder(0.01, 0); },
       {"aspect", "= 0", "(0, inf)"}},
      {"spheroid axis zero", [] { (void)gen::spheroid(0, 1); }, {"a", "= 0", "(0, inf)"}},
      {"inscribe with a profile of two points",
       [] {
         (void)gen::inscribe("x", gen::profile{{{0, 0}, {0.01, 0}}}, 3);
       },
       {"profile", "2 points", "[3, inf)"}},
      {"inscribe with no spheres",
       [] { (void)gen::inscribe("x", gen::cylinder(0.01, 2), 0); },
       {"n", "0", "[1,"}},
      {"santos particle 5",
       [] { (void)gen::santos_particle(5); },
       {"santos_particle: k", "= 5", "[1, 4]"}},
      {"sand grain of no spheres",
       [] { (void)gen::sand_grain("s", 0, 1.5, 1e-9, 1); },
       {"elements", "= 0", "[2, 20]"}},
      // size distributions
      {"single diameter zero",
       sizes([] { return insert::size_distribution::single(0); }),
       {"diameter", "= 0", "(0, inf)"}},
      {"uniform inverted",
       sizes([] { return insert::size_distribution::uniform(0.02, 0.01); }),
       {"largest", "0.01", "allowed range"}},
      {"uniform smallest negative",
       sizes([] { return insert::size_distribution::uniform(-0.01, 0.01); }),
       {"smallest", "-0.01", "(0, inf)"}},
      {"normal deviation negative",
       sizes([] { return insert::size_distribution::normal(0.01, -0.001, 0.005, 0.02); }),
       {"deviation", "-0.001", "allowed range"}},
      {"lognormal median zero",
       sizes([] { return insert::size_distribution::lognormal(0, 0.1, 0.005, 0.02); }),
       {"median", "= 0", "(0, inf)"}},
      {"classes empty",
       sizes([] { return insert::size_distribution::classes({}); }),
       {"classes", "no classes", "[1, inf)"}},
      // regions, fills, streams, sinks, observers
      {"box region inverted",
       [] {
         insert::box_region{{1, 0, 0}, {0, 1, 1}}.prepare("fill: region");
       },
       {"fill: region", "low", "high"}},
      {"cylinder region radius zero",
       [] {
         insert::cylinder_region r{.radius = 0, .length = 1};
         r.prepare("fill: region");
       },
       {"fill: region: radius", "= 0", "(0, inf)"}},
      {"stream rate zero",
       [m] {
         (void)insert::stream(insert::box_region{{0, 0, 0}, {1, 1, 1}},
                              insert::size_distribution::single(0.01), m.glass,
                              insert::stream_rate::count(0), 1);
       },
       {"stream: rate", "= 0", "(0, inf)"}},
      {"stream interval zero",
       [m] {
         (void)insert::stream(insert::box_region{{0, 0, 0}, {1, 1, 1}},
                              insert::size_distribution::single(0.01), m.glass,
                              insert::stream_rate::count(10), 1, vec3::Zero(), {.interval = 0});
       },
       {"stream: interval", "= 0", "[1, inf)"}},
      {"stream stop before start",
       [m] {
         (void)insert::stream(
             insert::box_region{{0, 0, 0}, {1, 1, 1}}, insert::size_distribution::single(0.01),
             m.glass, insert::stream_rate::count(10), 1, vec3::Zero(), {.start = 2, .stop = 1});
       },
       {"stream: stop", "= 1", "(2, inf]"}},
      {"sink interval zero",
       [] { (void)insert::sink(insert::below_plane{}, 0); },
       {"sink: interval", "= 0", "[1, inf)"}},
      {"every interval zero",
       [] { (void)every(0.0, [](const auto&) {}); },
       {"every: interval", "= 0", "(0, inf)"}},
      {"checkpoints never",
       [] { (void)io::checkpoints("x", {}); },
       {"every_steps = 0", "every_seconds = 0", "[1, inf)"}},
      {"checkpoints keep zero",
       [] { (void)io::checkpoints("x", {.every_steps = 1, .keep = 0}); },
       {"keep", "= 0", "[1, inf)"}},
      {"checkpoints negative seconds",
       [] { (void)io::checkpoints("x", {.every_steps = 1, .every_seconds = -1}); },
       {"every_seconds", "= -1", "[0, inf)"}},
      // files
      {"clump file missing",
       [] { (void)io::read_clump_elements("/nonexistent/c.txt"); },
       {"clump file", "/nonexistent/c.txt", "cannot be opened"}},
      {"checkpoint missing",
       run_with([](auto& s) { io::load_checkpoint(s, "/nonexistent/x.pebble"); }),
       {"checkpoint", "/nonexistent/x.pebble", "cannot be opened"}},
  };
}

}  // namespace

TEST_CASE("every bad input is refused naming the parameter, the value and the allowed range") {
  const std::vector<bad_input> inputs = battery();
  CHECK(inputs.size() >= 100);
  for (const bad_input& input : inputs) {
    const std::string what = input.what;
    INFO(what);
    const std::string message = test::message_of<invalid_parameter>(input.call);
    for (const std::string& name : input.message_names)
      CHECK_MESSAGE(test::contains(message, name), what, ": '", name, "' is not in: ", message);
  }
}
