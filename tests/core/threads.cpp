// Threads: a simulation on 2 or 3 threads takes the steps one thread takes, up to the order of
// floating-point additions, for every shape, both integrators, a rolling model and walls; the
// energy ledger still balances; a runaway overlap names the same contact; bad thread counts are
// refused; the team runs every member once per task and hands a member's exception on, and
// its pacing leaves the team only for a faster caller alone.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <support/digest.hpp>
#include <support/errors.hpp>
#include <support/ledger_run.hpp>
#include <support/packed_box.hpp>
#include <support/scenes.hpp>

namespace {

using namespace pebble;

template <class Sim>
double largest_force(const Sim& sim) {
  double f = 0;
  for (std::uint32_t b = 0; b < sim.size(); ++b) f = std::max(f, sim.force({b}).norm());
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
      worst_load = std::max({worst_load, (threaded.force({b}) - serial.force({b})).norm() / scale,
                             (threaded.torque({b}) - serial.torque({b})).norm() / scale / 0.004});
    CHECK(worst_load <= 1e-12);
    Sim reference = serial;
    for (int k = 0; k < steps; ++k) {
      reference.step();
      threaded.step();
    }
    double worst_position = 0, worst_velocity = 0;
    for (std::uint32_t b = 0; b < serial.size(); ++b) {
      worst_position =
          std::max(worst_position, (threaded.position({b}) - reference.position({b})).norm());
      worst_velocity =
          std::max(worst_velocity, (threaded.velocity({b}) - reference.velocity({b})).norm());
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
    check_threads_agree([&] { return test::packed_box<test::packed_config<Shape>>(m); }, 300);
  }
  SUBCASE("symplectic Euler") {
    check_threads_agree(
        [&] {
          return test::packed_box<test::packed_config<Shape, integrate::symplectic_euler>>(m);
        },
        300);
  }
}

TEST_CASE_TEMPLATE("a run on two threads repeats bit for bit", Shape, shape::sphere, shape::clump) {
  // The split is a function of the scene and every sum runs in lane order, whichever thread
  // claims which lane: three runs give one digest.
  const test::glass_and_wall m;
  auto digest_of_run = [&] {
    auto sim = test::packed_box<test::packed_config<Shape>>(m);
    sim.threads(2);
    sim.run(400 * sim.time_step());
    return test::state_digest(sim);
  };
  const std::uint64_t first = digest_of_run();
  CHECK(digest_of_run() == first);
  CHECK(digest_of_run() == first);
}

TEST_CASE("threads keep the energy ledger balanced") {
  const test::glass_and_wall m;
  auto sim =
      test::packed_box<test::packed_config<shape::clump, integrate::velocity_verlet, true>>(m);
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
    auto sim = test::packed_box<test::packed_config<shape::sphere>>(m);
    sim.threads(threads);
    const particle_id last{static_cast<std::uint32_t>(sim.size() - 1)};
    sim.set_velocity(last, {0, 0, -200});
    sim.set_velocity({0}, {0, 0, -160});
    return test::message_of<simulation_error>([&] { sim.run(200 * sim.time_step()); });
  };
  const std::string one = failing(1);
  CHECK(test::contains(one, "particle #323 overlaps particle #359"));
  CHECK(failing(2) == one);
  CHECK(failing(3) == one);
}

TEST_CASE("thread counts outside [1, 256] are refused") {
  const test::glass_and_wall m;
  auto sim = test::packed_box<test::packed_config<shape::sphere>>(m);
  for (unsigned bad : {0u, 257u}) {
    const std::string message = test::message_of([&] { sim.threads(bad); });
    CHECK(test::contains(message, "threads: " + std::to_string(bad)));
    CHECK(test::contains(message, "[1, 256]"));
  }
  CHECK(sim.threads() == 1);
  sim.threads(2);
  CHECK(sim.threads() == 2);
}

TEST_CASE("a team runs every lane once per task and passes on a lane's exception") {
  detail::thread_team team(3);
  constexpr unsigned lanes = 7;
  std::atomic<int> calls[lanes] = {};
  auto count = [&](unsigned lane) { ++calls[lane]; };
  for (int k = 0; k < 1000; ++k) team.run(lanes, count);
  for (const auto& c : calls) CHECK(c.load() == 1000);
  auto throwing = [&](unsigned lane) {
    if (lane == 2 || lane == 5) throw std::runtime_error("lane " + std::to_string(lane));
  };
  CHECK_THROWS_WITH_AS(team.run(lanes, throwing), "lane 2", std::runtime_error);
  team.run(lanes, count);  // the team still works afterwards
  CHECK(calls[2].load() == 1001);
  CHECK(calls[5].load() == 1001);
}

TEST_CASE("the team's pacing probes only when tasks stall, and keeps the faster way") {
  using pacing = detail::team_pacing;
  using us = std::chrono::microseconds;
  const auto run = [](pacing& p, unsigned tasks, us together, us alone, bool stalled) {
    for (unsigned k = 0; k < tasks; ++k)
      p.record(p.alone() ? alone : together, !p.alone() && stalled);
  };
  SUBCASE("a quiet machine: never alone, not even for a probe") {
    pacing p;
    for (unsigned k = 0; k < 100 * pacing::shortest_window; ++k) {
      p.record(us(10), false);
      REQUIRE_FALSE(p.alone());
    }
  }
  SUBCASE("stalls on a busy machine: alone once its probe is faster, the team back once not") {
    pacing p;
    run(p, pacing::shortest_window, us(50), us(20), true);
    CHECK(p.alone());  // the probe of the caller alone
    run(p, pacing::probe, us(50), us(20), true);
    CHECK(p.alone());  // it won
    run(p, pacing::shortest_window, us(50), us(20), true);
    CHECK_FALSE(p.alone());  // a probe of the team, which loses
    run(p, pacing::probe, us(50), us(20), true);
    CHECK(p.alone());
    // The competitor has gone: the team's next probe wins and stays.
    run(p, 2 * pacing::shortest_window, us(10), us(20), false);
    CHECK_FALSE(p.alone());
    run(p, pacing::probe + 10 * pacing::shortest_window, us(10), us(20), false);
    CHECK_FALSE(p.alone());
  }
  SUBCASE("stalls that still beat the caller alone keep the team") {
    pacing p;
    run(p, pacing::shortest_window + pacing::probe, us(15), us(20), true);
    CHECK_FALSE(p.alone());
  }
  SUBCASE("a stall in fewer than one task in stall_share is no reason to probe") {
    pacing p;
    for (unsigned k = 0; k < 10 * pacing::shortest_window; ++k) {
      p.record(us(10), k % (2 * pacing::stall_share) == 0);
      REQUIRE_FALSE(p.alone());
    }
  }
}
