// Whole-wall motion: the ready-made profiles against their closed forms, every kind's geometry
// moved rigidly by a step, a stamp following its half sine, a turning paddle the neighbour
// lists must not miss, a disc turned as a whole against a spinning one, a conveyor, the servo
// and its stability limits, removal, the refusal of bad motion parameters, and the wall-load
// time series.
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <support/csv_read.hpp>
#include <support/errors.hpp>
#include <support/scenes.hpp>
#include <vector>

namespace {

using namespace pebble;
using test::close_to;
using test::relative;
using test::same;

constexpr double pi = 3.14159265358979323846;

struct moving_config : test::bundle<contact::hertz_mindlin, rolling::none,
                                    integrate::velocity_verlet, true, shape::sphere> {
  using walls = pebble::walls<wall::plane, wall::disc, wall::rectangle>;
};
struct servo_config
    : test::bundle<contact::hookean, rolling::none, integrate::velocity_verlet, false> {};

/// The rate of p at t by a central difference, for comparison with the rate p states.
double difference_rate(const wall::profile& p, double t, double h = 1e-7) {
  return (p(t + h).value - p(t - h).value) / (2 * h);
}

}  // namespace

TEST_CASE("profiles: values and rates against their closed forms") {
  SUBCASE("steady") {
    const wall::profile p = wall::steady(0.3);
    CHECK(p(2.0).value == close_to(0.6));
    CHECK(p(2.0).rate == 0.3);
  }
  SUBCASE("ramp: t^2 rise to the rate, then linear, continuous at the end of the ramp") {
    const wall::profile p = wall::ramp(2.0, 0.5);
    CHECK(p(0.25).value == close_to(0.5 * 2.0 * 0.0625 / 0.5));
    CHECK(p(0.25).rate == close_to(1.0));
    CHECK(p(0.5 - 1e-12).value == relative(p(0.5).value, 1e-10));
    CHECK(p(1.5).value == close_to(2.0 * (1.5 - 0.25)));
    for (const double t : {0.1, 0.3, 0.7, 2.0})
      CHECK(p(t).rate == relative(difference_rate(p, t), 1e-6));
  }
  SUBCASE("sinusoid") {
    const wall::profile p = wall::sinusoid(0.01, 0.2, 0.3);
    for (const double t : {0.0, 0.05, 0.13, 0.41}) {
      CHECK(p(t).value == close_to(0.01 * std::sin(2 * pi * t / 0.2 + 0.3)));
      CHECK(p(t).rate == relative(difference_rate(p, t), 1e-6));
    }
  }
  SUBCASE("half sine: |sin| cycles of the given duration, then at rest") {
    const double a = 1.5e-4, T = 0.1;
    const wall::profile p = wall::half_sine(a, T, 3);
    CHECK(p(0.05).value == close_to(a));
    CHECK(p(0.15).value == close_to(a));  // the second cycle's peak
    CHECK(p(0.125).value == close_to(a * std::sin(pi * 0.25)));
    CHECK(p(0.3).value == close_to(0.0));
    CHECK(p(0.35).rate == 0.0);
    for (const double t : {0.02, 0.07, 0.13, 0.24})
      CHECK(p(t).rate == relative(difference_rate(p, t), 1e-6));
    CHECK(p(0.1 - 1e-9).rate == relative(-a * pi / T, 1e-6));  // the rate reverses at a cycle's end
    CHECK(p(0.1 + 1e-9).rate == relative(a * pi / T, 1e-6));
  }
}

TEST_CASE("bad motion parameters are refused, naming them") {
  CHECK(test::contains(test::message_of<invalid_parameter>([] { wall::ramp(1, 0); }),
                       "wall::ramp: duration"));
  CHECK(test::contains(test::message_of<invalid_parameter>([] { wall::sinusoid(1, -1); }),
                       "wall::sinusoid: period"));
  CHECK(test::contains(test::message_of<invalid_parameter>([] { wall::half_sine(1, 0.1, 0); }),
                       "cycles is 0; allowed range [1,"));
  CHECK(test::contains(
      test::message_of<invalid_parameter>([] { wall::along(vec3::Zero(), wall::steady(1)); }),
      "wall::along: direction has length 0"));

  const test::glass_and_wall m;
  simulation<moving_config> sim(m.mats);
  const auto floor = sim.add_wall(wall::plane{}, m.steel);
  CHECK(test::contains(test::message_of<invalid_parameter>([&] {
                         sim.set_wall_motion(floor,
                                             {.axis = vec3::Zero(), .angle = wall::steady(1)});
                       }),
                       "set_wall_motion: plane #0.axis has length 0"));
  CHECK(test::contains(test::message_of<invalid_parameter>([&] {
                         sim.set_wall_servo(floor, {.target_force = 1, .gain = 0, .max_speed = 1});
                       }),
                       "set_wall_servo: plane #0.gain"));
  CHECK(test::contains(test::message_of<invalid_parameter>([&] {
                         sim.add_wall(wall::plane{.conveyor = {0, 0.1, 0.1}}, m.steel);
                       }),
                       "add_wall: plane #1.conveyor has the component 0.1 m/s along the "
                       "surface's normal"));
  CHECK(test::contains(test::message_of<invalid_parameter>(
                           [&] { sim.set_wall_velocity(wall_id<wall::plane>{3}, vec3::Zero()); }),
                       "plane #3 is outside the allowed range [0, 1)"));
}

TEST_CASE("a step of whole-wall motion moves every kind's geometry rigidly") {
  // A turn of 0.7 rad about a general axis through a pivot, and a shift: distances from the
  // moved wall to moved points equal the distances before, and normals turn with the wall.
  wall::rigid_step step;
  step.turn = Eigen::AngleAxisd(0.7, vec3(1, 2, 3).normalized()).toRotationMatrix();
  step.pivot = {0.02, -0.01, 0.03};
  step.shift = {0.005, 0.01, -0.02};
  const auto check_kind = [&](auto w) {
    w.prepare("test");
    auto moved = w;
    moved.move(step);
    CAPTURE(decltype(w)::name);
    for (const vec3& x : {vec3(0.01, 0.02, 0.03), vec3(-0.04, 0.01, 0.06), vec3(0.1, 0.1, -0.02),
                          vec3(0.003, 0.001, 0.011)}) {
      CHECK(moved.signed_distance(step.point(x)) == close_to(w.signed_distance(x)));
      CHECK(same(moved.normal_at(step.point(x)), step.direction(w.normal_at(x)), 1e-11));
      CHECK(same(moved.velocity_at(step.point(x)), step.direction(w.velocity_at(x)), 1e-11));
    }
  };
  check_kind(wall::plane{{0, 0, 0.01}, {0, 0.3, 1}, {0.1, 0, 0}});
  check_kind(wall::cylinder{.base = {0, 0, -0.05}, .radius = 0.03, .length = 0.1, .spin = 2});
  check_kind(wall::frustum{.length = 0.1, .start_radius = 0.01, .end_radius = 0.04, .spin = 1});
  check_kind(wall::disc{.centre = {0, 0, 0.02}, .radius = 0.05, .inner_radius = 0.01, .spin = 3});
  check_kind(wall::rectangle{.centre = {0.01, 0, 0},
                             .half_length_u = 0.03,
                             .half_length_v = 0.02,
                             .conveyor = {0, 0.2, 0}});
  check_kind(wall::polygon({{0, 0, 0}, {0.05, 0, 0}, {0.06, 0.04, 0}, {0, 0.03, 0}}, {0.1, 0, 0}));
  check_kind(wall::mesh({{0, 0, 0}, {0.05, 0, 0}, {0.06, 0.04, 0.01}, {0, 0.03, -0.02}},
                        {{0, 1, 2}, {0, 2, 3}}));
}

TEST_CASE("a stamp on a half sine follows U(t), and its surface moves at U'(t)") {
  const test::glass_and_wall m;
  simulation<moving_config> sim(m.mats);
  const double z0 = 0.05, a = 1.5e-4, T = 0.01;
  sim.add(shape::sphere{0.002}, m.glass, {0, 0, 0.01});  // far from the stamp
  const auto stamp = sim.add_wall(wall::plane{{0, 0, z0}, {0, 0, -1}}, m.steel);
  const wall::profile u = wall::half_sine(a, T, 2);
  sim.set_wall_motion(stamp, {.shift = wall::along({0, 0, -1}, u)});
  sim.time_step(1e-5);
  double worst_position = 0, worst_velocity = 0;
  while (sim.time() < 2.5 * T) {
    sim.step();
    worst_position =
        std::max(worst_position, std::abs(sim.wall(stamp).point.z() - (z0 - u(sim.time()).value)));
    worst_velocity =
        std::max(worst_velocity,
                 std::abs(sim.wall_velocity_at(stamp, vec3::Zero()).z() + u(sim.time()).rate));
  }
  CHECK(worst_position < 1e-12 * z0);
  CHECK(worst_velocity < 1e-9 * a * pi / T);
  CHECK(sim.wall(stamp).point.z() == close_to(z0));  // back where it started after two cycles
}

TEST_CASE("a paddle turning about an axis through a pivot sweeps a resting sphere along") {
  // The paddle is a plate of 0.1 m reaching out from the z axis and turning about it at 10 rad/s
  // from 30 degrees behind the sphere: at the start the sphere is 5 cm from it, far beyond the
  // skin, so only the lists' accounting for the turn (a point at rho moves rho dtheta) brings
  // it into a candidate list in time. Missed, the paddle would pass through it.
  const test::glass_and_wall m({}, {.restitution = 0.5, .friction = 0.0});
  simulation<moving_config> sim(m.mats);
  const double r = 0.003, rho = 0.08, omega = 10;
  const vec3 start(rho * std::cos(pi / 6), rho * std::sin(pi / 6), 0);
  const particle_id p = sim.add(shape::sphere{r}, m.glass, start);
  const auto paddle = sim.add_wall(wall::rectangle{.centre = {0.05, 0, 0},
                                                   .direction_u = {1, 0, 0},
                                                   .direction_v = {0, 0, 1},
                                                   .half_length_u = 0.05,
                                                   .half_length_v = 0.01},
                                   m.steel);
  sim.set_wall_motion(paddle,
                      {.pivot = vec3::Zero(), .axis = {0, 0, 1}, .angle = wall::steady(omega)});
  sim.time_step(0.1 * sim.rayleigh_time_step());
  double deepest = 0;
  while (sim.time() < 0.1) {
    sim.step();
    deepest = std::max(deepest, observe(sim).max_overlap);
  }
  // The paddle pushes the frictionless sphere along its normal; once it leaves the sphere runs
  // at least as fast as the paddle point it left (about omega rho), away from the paddle.
  CHECK(sim.velocity(p).norm() > 0.9 * omega * rho);
  CHECK(deepest < 0.05 * r);
  const vec3 normal = sim.wall(paddle).normal();
  CHECK(std::abs(normal.dot(vec3(-std::sin(omega * sim.time()), std::cos(omega * sim.time()),
                                 0))) == close_to(1.0));
}

TEST_CASE("a disc turned as a whole carries a sphere as the same disc spinning does") {
  // Spinning (the surface slides, the geometry stays) and turning the whole disc about its own
  // normal are the same motion of the surface: the sphere's path agrees to round-off, ends
  // rolling at 2/7 of the surface speed (as on a belt), and the ledger books the wall's work and
  // balances.
  const double mu = 0.3, g = 9.81, r = 0.002, rho0 = 0.1, omega = wall::rpm(30);
  const test::glass_and_wall m({}, {.restitution = 0.5, .friction = mu});
  const auto run = [&](bool whole) {
    simulation<moving_config> sim(m.mats);
    const auto base = sim.add_wall(
        wall::disc{.normal = {0, 0, 1}, .radius = 0.2, .spin = whole ? 0.0 : omega}, m.steel);
    if (whole)
      sim.set_wall_motion(base,
                          {.pivot = vec3::Zero(), .axis = {0, 0, 1}, .angle = wall::steady(omega)});
    const particle_id p = sim.add(shape::sphere{r}, m.glass, {rho0, 0, r});
    sim.gravity({0, 0, -g});
    sim.time_step(0.1 * sim.rayleigh_time_step());
    while (sim.time() < 3 * 2 * omega * rho0 / (7 * mu * g)) sim.step();
    const observables o = observe(sim);
    const energy_ledger& l = sim.ledger();
    CHECK(std::abs(o.kinetic_translational + o.kinetic_rotational -
                   sim.ledger_initial_kinetic_energy() - l.total_work()) <= 1e-6 * l.wall_work);
    CHECK(l.wall_work > 0);
    return std::pair{sim.position(p), sim.velocity(p)};
  };
  const auto [x_spin, v_spin] = run(false);
  const auto [x_whole, v_whole] = run(true);
  CHECK(test::close(x_whole, x_spin, 1e-9));
  CHECK(test::close(v_whole, v_spin, 1e-6));
  CHECK(v_whole.norm() == relative(2 * omega * x_whole.head<2>().norm() / 7, 0.03));
}

TEST_CASE("a sphere set down on a conveyor is dragged at mu g and ends at 2/7 of the belt speed") {
  const double mu = 0.3, g = 9.81, r = 0.002, belt = 0.2;
  const test::glass_and_wall m({}, {.restitution = 0.5, .friction = mu});
  simulation<moving_config> sim(m.mats);
  sim.add_wall(wall::plane{.conveyor = {belt, 0, 0}}, m.steel);
  const particle_id p = sim.add(shape::sphere{r}, m.glass, {0, 0, r});
  sim.gravity({0, 0, -g});
  sim.time_step(0.1 * sim.rayleigh_time_step());
  const double stick = 2 * belt / (7 * mu * g);
  while (sim.time() < 0.5 * stick) sim.step();
  CHECK(sim.velocity(p).x() == relative(mu * g * sim.time(), 0.02));
  while (sim.time() < 1.5 * stick) sim.step();
  CHECK(sim.velocity(p).x() == relative(2 * belt / 7, 0.01));
  CHECK(std::abs(sim.velocity(p).y()) < 1e-9 * belt);
}

TEST_CASE("a servo wall holds its target force; gains beyond the stability limits do not") {
  // A sphere between a fixed floor and a servo plate, linear springs k: at rest both contacts
  // carry the target F with overlap F / k. The plate feels the two springs in series, k / 2,
  // and the sphere vibrates between them at omega0 = sqrt(2 k / m). wall/servo.hpp's limits:
  // gain k dt <= 1 (the step's correction must not overshoot) and gain k <= 0.1 omega0 (the
  // plate must follow the sample slower than it vibrates). At 0.1 omega0 it settles; at
  // gain k dt = 8 the first limit fails (the factor 1 - gain (k / 2) dt is -3), and at
  // gain k dt = 0.5, within the first, the second does (gain k = 6.4 omega0): neither settles.
  const double k = 1e4, r = 0.005, target = 1.0, dt = 2e-5;
  const test::glass_and_wall m({.restitution = 0.3}, {.restitution = 0.3, .friction = 0.3});
  const double mass = 2500 * 4.0 / 3.0 * pi * r * r * r, omega0 = std::sqrt(2 * k / mass);
  const auto run = [&](double gain) {
    simulation<servo_config> sim(m.mats, contact::hookean{.normal_stiffness = k});
    sim.add_wall(wall::plane{}, m.rigid);
    const auto plate = sim.add_wall(wall::plane{{0, 0, 2 * r + 1e-4}, {0, 0, -1}}, m.rigid);
    const particle_id p = sim.add(shape::sphere{r}, m.glass, {0, 0, r});
    sim.time_step(dt);
    sim.set_wall_servo(
        plate, {.direction = {0, 0, -1}, .target_force = target, .gain = gain, .max_speed = 0.05});
    double late_error = 0;
    for (int s = 0; s < 20000; ++s) {
      sim.step();
      if (s >= 19000)
        late_error = std::max(late_error, std::abs(sim.wall_force(plate).z() - target));
    }
    return std::pair{late_error, sim.position(p).z()};
  };
  const auto [settled_error, height] = run(0.1 * omega0 / k);
  CHECK(settled_error < 1e-6 * target);
  CHECK(r - height == relative(target / k, 1e-4));  // the floor's overlap is F / k
  CHECK(run(8 / (k * dt)).first > 0.2 * target);
  CHECK(run(0.5 / (k * dt)).first > 0.2 * target);
}

TEST_CASE("a servo's target changed between steps is held, without restarting the wall") {
  // The plate of the test above, settled at 1 N, then asked for 2 N: the floor's overlap
  // follows to F / k. A wall no servo holds, or a negative force, is refused.
  const double k = 1e4, r = 0.005, dt = 2e-5;
  const test::glass_and_wall m({.restitution = 0.3}, {.restitution = 0.3, .friction = 0.3});
  const double mass = 2500 * 4.0 / 3.0 * pi * r * r * r, omega0 = std::sqrt(2 * k / mass);
  simulation<servo_config> sim(m.mats, contact::hookean{.normal_stiffness = k});
  const auto floor = sim.add_wall(wall::plane{}, m.rigid);
  const auto plate = sim.add_wall(wall::plane{{0, 0, 2 * r + 1e-4}, {0, 0, -1}}, m.rigid);
  const particle_id p = sim.add(shape::sphere{r}, m.glass, {0, 0, r});
  sim.time_step(dt);
  sim.set_wall_servo(
      plate,
      {.direction = {0, 0, -1}, .target_force = 1, .gain = 0.1 * omega0 / k, .max_speed = 0.05});
  for (int s = 0; s < 20000; ++s) sim.step();
  CHECK(r - sim.position(p).z() == relative(1 / k, 1e-4));
  for (int s = 0; s < 20000; ++s) {
    sim.set_wall_servo_target(plate, 2);  // every step, as a stress path sets it
    sim.step();
  }
  CHECK(std::abs(sim.wall_force(plate).z() - 2) < 1e-6);
  CHECK(r - sim.position(p).z() == relative(2 / k, 1e-4));
  CHECK_THROWS_AS(sim.set_wall_servo_target(floor, 1), invalid_parameter);
  CHECK_THROWS_AS(sim.set_wall_servo_target(plate, -1), invalid_parameter);
}

TEST_CASE("a removed wall touches nothing and its id is refused; the others keep theirs") {
  const test::glass_and_wall m;
  simulation<moving_config> sim(m.mats);
  const auto floor = sim.add_wall(wall::plane{}, m.steel);
  const auto side = sim.add_wall(wall::plane{{-0.1, 0, 0}, {1, 0, 0}}, m.steel);
  const particle_id p = sim.add(shape::sphere{0.002}, m.glass, {0, 0, 0.002});
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.1 * sim.rayleigh_time_step());
  for (int s = 0; s < 200; ++s) sim.step();
  CHECK(sim.wall_force(floor).z() < 0);
  sim.remove_wall(floor);
  for (int s = 0; s < 200; ++s) sim.step();
  CHECK(sim.velocity(p).z() < -0.5 * 9.81 * 200 * sim.time_step());  // falling freely
  CHECK(test::contains(test::message_of<invalid_parameter>([&] { sim.wall_force(floor); }),
                       "wall_force: plane #0 has been removed"));
  CHECK(test::contains(
      test::message_of<invalid_parameter>([&] { sim.set_wall_enabled(floor, true); }),
      "plane #0 has been removed"));
  CHECK(sim.wall(side).point.x() == -0.1);
  int listed = 0;
  sim.for_each_wall([&](const auto&, auto, const vec3&) { ++listed; });
  CHECK(listed == 1);
}

TEST_CASE("a motion that gives a non-finite value stops the run, naming the wall") {
  const test::glass_and_wall m;
  simulation<moving_config> sim(m.mats);
  sim.add_wall(wall::plane{}, m.steel);
  const auto lid = sim.add_wall(wall::plane{{0, 0, 0.1}, {0, 0, -1}}, m.steel);
  sim.add(shape::sphere{0.002}, m.glass, {0, 0, 0.05});
  sim.set_wall_motion(lid, {.shift = [](double t) {
                        return wall::translation_value{
                            {0, 0, t > 1e-4 ? std::numeric_limits<double>::quiet_NaN() : 0},
                            vec3::Zero()};
                      }});
  sim.time_step(1e-5);
  const std::string message = test::message_of<simulation_error>([&] { sim.run(1e-3); });
  CHECK(test::contains(message, "wall plane #1: its motion gave a non-finite"));
}

TEST_CASE("wall-load series: rows per step, and interval means that are the means of those") {
  // A sphere resting on a floor: each interval's mean force is the mean of its steps' forces,
  // and once at rest the weight; the torque about a point beside it is (x_c - p) x F.
  const auto dir = std::filesystem::temp_directory_path() / "pebble_test_wall_loads";
  std::filesystem::remove_all(dir);
  const test::glass_and_wall m;
  simulation<moving_config> sim(m.mats);
  const double r = 0.002, g = 9.81;
  const auto floor = sim.add_wall(wall::plane{}, m.steel);
  sim.add(shape::sphere{r}, m.glass, {0.01, 0, r});
  sim.gravity({0, 0, -g});
  sim.time_step(1e-6);
  const vec3 about(0, 0.02, 0);
  CHECK(test::contains(test::message_of<invalid_parameter>(
                           [&] { io::wall_load_writer(dir / "bad.csv", floor, -1.0); }),
                       "wall_load_writer: interval = -1"));
  sim.run(2e-2, io::wall_load_writer(dir / "steps.csv", floor, 0.0, about),
          io::wall_load_writer(dir / "means.csv", floor, 1e-3, about));
  const auto steps = test::read_csv(dir / "steps.csv").rows;
  const auto means = test::read_csv(dir / "means.csv").rows;
  REQUIRE(steps.size() == 20000);
  REQUIRE(means.size() == 20);
  for (std::size_t i = 0; i < means.size(); ++i) {
    CHECK(means[i][7] == 1000);
    double fz = 0, tx = 0;
    for (std::size_t s = 1000 * i; s < 1000 * (i + 1); ++s) {
      fz += steps[s][3] / 1000;
      tx += steps[s][4] / 1000;
    }
    CHECK(means[i][3] == relative(fz, 1e-9));  // the files hold 12 digits
    CHECK(means[i][4] == relative(tx, 1e-9));
  }
  const double weight = 2500 * 4.0 / 3.0 * pi * r * r * r * g;
  CHECK(-means.back()[3] == relative(weight, 1e-3));
  // F = (0, 0, -W) at (0.01, 0, 0): (x_c - p) x F = (0.01, -0.02, 0) x (0, 0, -W).
  CHECK(-means.back()[4] == relative(-0.02 * weight, 1e-3));
  CHECK(-means.back()[5] == relative(-0.01 * weight, 1e-3));
}

TEST_CASE("changing a wall's motion between steps keeps every contact and its history") {
  // A sphere dragged by a floor sliding at 0.05 m/s: its contact's tangential spring carries
  // the drag. Halfway the floor's motion is set again, to the same translation written as a
  // profile: the path goes on as if nothing was set (to round-off), which a contact that lost
  // its spring would not (it would slip back and catch up).
  const test::glass_and_wall m({}, {.restitution = 0.5, .friction = 0.5});
  const auto run = [&](bool reset) {
    simulation<moving_config> sim(m.mats);
    const auto floor = sim.add_wall(wall::plane{}, m.rigid);
    const double r = 0.005;
    const particle_id p = sim.add(shape::sphere{r}, m.glass, {0, 0, r - 1e-6});
    sim.gravity({0, 0, -9.81});
    sim.time_step(0.1 * sim.rayleigh_time_step());
    sim.set_wall_velocity(floor, {0.05, 0, 0});
    for (int k = 0; k < 300; ++k) sim.step();
    if (reset) sim.set_wall_motion(floor, {.shift = wall::along({1, 0, 0}, wall::steady(0.05))});
    for (int k = 0; k < 300; ++k) sim.step();
    return std::pair{sim.position(p), sim.velocity(p)};
  };
  const auto [x_kept, v_kept] = run(false);
  const auto [x_reset, v_reset] = run(true);
  CHECK(test::close(x_reset, x_kept, 1e-12));
  CHECK(test::close(v_reset, v_kept, 1e-9));
}
