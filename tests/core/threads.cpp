// Threads: a simulation on 2 or 3 threads takes the steps one thread takes, up to the order of
// floating-point additions, for every shape, both integrators, a rolling model and walls; the
// energy ledger still balances; a runaway overlap names the same contact; bad thread counts are
// refused; the team runs every member once per task and hands a member's exception on.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <random>
#include <stdexcept>
#include <support/errors.hpp>
#include <support/ledger_run.hpp>
#include <support/scenes.hpp>

namespace {

using namespace pebble;

template <class Shape, class Integrator = integrate::velocity_verlet, bool Ledger = false>
using config = test::bundle<contact::hertz_mindlin, rolling::constant_torque, Integrator, Ledger,
                            Shape>;

template <class Shape>
Shape body_shape() {
  if constexpr (std::is_same_v<Shape, shape::sphere>)
    return shape::sphere{0.004};
  else if constexpr (std::is_same_v<Shape, shape::axisymmetric_clump>)
    return shape::axisymmetric_clump("rod", {{-0.003, 0.003}, {0, 0.0035}, {0.003, 0.003}});
  else
    return shape::clump("ell",
                        {{{0, 0, 0}, 0.003}, {{0.004, 0, 0}, 0.003}, {{0, 0.004, 0.001}, 0.0025}});
}

/// Lattice spacing: a little below the body's extent, so that neighbours press on each other.
template <class Shape>
constexpr double spacing_of() {
  if constexpr (std::is_same_v<Shape, shape::sphere>)
    return 0.0076;
  else
    return 0.0112;
}

template <class Shape>
auto random_orientation(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  if constexpr (std::is_same_v<Shape, shape::axisymmetric_clump>)
    return vec3(q * vec3::UnitX());
  else
    return q;
}

/// 6 x 6 x 10 bodies on a lattice tighter than their size, in a box: every body is pushed by
/// its neighbours from the first step, and by the floor and side walls, so contacts cross every
/// split between threads.
template <class Cfg>
simulation<Cfg> packed_box(const test::glass_and_wall& m) {
  using Shape = typename Cfg::shape;
  simulation<Cfg> sim(m.mats);
  const Shape s = body_shape<Shape>();
  const double spacing = spacing_of<Shape>(), side = 6 * spacing;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-1e-4, 1e-4);
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) {
        const vec3 x = vec3(i + 0.5, j + 0.5, k + 0.5) * spacing +
                       vec3(jitter(rng), jitter(rng), jitter(rng));
        const vec3 v(0.1 * jitter(rng) / 1e-4, 0, -0.2);
        if constexpr (std::is_same_v<Shape, shape::sphere>)
          sim.add(s, m.glass, x, v, vec3(0, 30, 0));
        else
          sim.add(s, m.glass, x, random_orientation<Shape>(rng), v, vec3(0, 30, 0));
      }
  sim.add_wall(wall::plane{vec3::Zero(), vec3::UnitZ()}, m.steel);
  for (int axis = 0; axis < 2; ++axis) {
    sim.add_wall(wall::plane{vec3::Zero(), vec3::Unit(axis)}, m.steel);
    sim.add_wall(wall::plane{side * vec3::Unit(axis), -vec3::Unit(axis)}, m.steel);
  }
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.1 * sim.rayleigh_time_step());
  return sim;
}

template <class Sim>
double largest_force(const Sim& sim) {
  double f = 0;
  for (std::uint32_t b = 0; b < sim.size(); ++b) f = std::max(f, sim.force(b).norm());
  return f;
}

/// Runs the scene made by `make` on 2 and 3 threads alongside one thread and compares them: the
/// loads of the first evaluation to 1e-12 of the largest force, the state after `steps` steps to
/// 1e-9 of a body size and 1e-9 m/s (round-off grows through the collisions; seen: 3e-15 m,
/// 4e-11 m/s). The one-thread run is a copy, which also checks that a copy runs on its own.
template <class Make>
void check_threads_agree(Make&& make, int steps) {
  auto serial = make();
  using Sim = decltype(serial);
  serial.update_loads();
  REQUIRE(largest_force(serial) > 0);
  for (unsigned threads : {2u, 3u}) {
    Sim threaded = make();
    threaded.threads(threads);
    threaded.update_loads();
    const double scale = largest_force(serial);
    double worst_load = 0;
    for (std::uint32_t b = 0; b < serial.size(); ++b)
      worst_load = std::max({worst_load, (threaded.force(b) - serial.force(b)).norm() / scale,
                             (threaded.torque(b) - serial.torque(b)).norm() / scale / 0.004});
    CHECK(worst_load <= 1e-12);
    Sim reference = serial;
    for (int k = 0; k < steps; ++k) {
      reference.step();
      threaded.step();
    }
    double worst_position = 0, worst_velocity = 0;
    for (std::uint32_t b = 0; b < serial.size(); ++b) {
      worst_position =
          std::max(worst_position, (threaded.position(b) - reference.position(b)).norm());
      worst_velocity =
          std::max(worst_velocity, (threaded.velocity(b) - reference.velocity(b)).norm());
    }
    INFO("threads = ", threads);
    CHECK(worst_position <= 1e-9 * 0.004);
    CHECK(worst_velocity <= 1e-9);
    CHECK(threaded.list_builds() == reference.list_builds());
  }
}

}  // namespace

TEST_CASE_TEMPLATE("threads take the steps one thread takes", Shape, shape::sphere,
                   shape::axisymmetric_clump, shape::clump) {
  const test::glass_and_wall m;
  SUBCASE("velocity Verlet") {
    check_threads_agree([&] { return packed_box<config<Shape>>(m); }, 300);
  }
  SUBCASE("symplectic Euler") {
    check_threads_agree(
        [&] { return packed_box<config<Shape, integrate::symplectic_euler>>(m); }, 300);
  }
}

TEST_CASE("threads keep the energy ledger balanced") {
  const test::glass_and_wall m;
  auto sim = packed_box<config<shape::clump, integrate::velocity_verlet, true>>(m);
  sim.threads(2);
  const test::ledger_run r = test::run_with_ledger(sim, 500);
  REQUIRE(r.contact_steps > 400);  // the box is packed: contacts nearly every step
  CHECK(sim.ledger().normal_damping > 0);
  // The same bounds as on one thread (tests/laws/ledger.hpp).
  CHECK(r.worst_imbalance <= 1e-12 * r.largest_work);
  CHECK(r.least_damping >= -1e-12 * r.largest_work);
}

TEST_CASE("a runaway overlap names the same contact on any thread count") {
  // The last body is thrown down onto the one below it and the first into the floor, both too
  // deep in the same step: one thread finds the pair (in the last rows) before it visits the
  // walls, and threads must report that pair too.
  const test::glass_and_wall m;
  auto failing = [&](unsigned threads) {
    auto sim = packed_box<config<shape::sphere>>(m);
    sim.threads(threads);
    const auto last = static_cast<std::uint32_t>(sim.size() - 1);
    sim.set_velocity(last, {0, 0, -200});
    sim.set_velocity(0, {0, 0, -160});
    return test::message_of<simulation_error>([&] { sim.run(200 * sim.time_step()); });
  };
  const std::string one = failing(1);
  CHECK(test::contains(one, "particle #323 overlaps particle #359"));
  CHECK(failing(2) == one);
  CHECK(failing(3) == one);
}

TEST_CASE("thread counts outside [1, 256] are refused") {
  const test::glass_and_wall m;
  auto sim = packed_box<config<shape::sphere>>(m);
  for (unsigned bad : {0u, 257u}) {
    const std::string message = test::message_of([&] { sim.threads(bad); });
    CHECK(test::contains(message, "threads: " + std::to_string(bad)));
    CHECK(test::contains(message, "[1, 256]"));
  }
  CHECK(sim.threads() == 1);
  sim.threads(2);
  CHECK(sim.threads() == 2);
}

TEST_CASE("a team runs every member once per task and passes on a member's exception") {
  detail::thread_team team(3);
  std::atomic<int> calls[3] = {0, 0, 0};
  auto count = [&](unsigned member) { ++calls[member]; };
  for (int k = 0; k < 1000; ++k) team.run(count);
  for (const auto& c : calls) CHECK(c.load() == 1000);
  auto throwing = [&](unsigned member) {
    if (member == 2) throw std::runtime_error("member 2 failed");
  };
  CHECK_THROWS_WITH_AS(team.run(throwing), "member 2 failed", std::runtime_error);
  team.run(count);  // the team still works afterwards
  CHECK(calls[2].load() == 1001);
}
