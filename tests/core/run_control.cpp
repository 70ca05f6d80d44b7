// run_until: a sphere dropped onto a floor is stepped until it is at rest, which happens after
// it has bounced and before the time allowed; a condition that is never met stops at the time
// allowed; one already met takes no step. step(n), which takes each step's kick correction
// with the next step's advance, takes the steps of n calls of step() to the bit, for every
// shape, on one and two threads, with and without the passes in lanes.
#include <pebble/io/checkpoints.hpp>
#include <pebble/observe/progress.hpp>
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <support/bundle.hpp>
#include <support/digest.hpp>
#include <support/errors.hpp>
#include <support/packed_box.hpp>
#include <support/scenes.hpp>
#include <vector>

using namespace pebble;

namespace {

template <class Cfg>
struct in_lanes : Cfg {
  static constexpr bool vector_contacts = true;
};

/// 150 steps of the packed box (every body pushed from the first step) taken one call at a
/// time, in one call of step(150), and as run() without observers takes them.
template <class Cfg>
void check_step_counts(unsigned threads) {
  const test::glass_and_wall m;
  auto one_by_one = test::packed_box<Cfg>(m);
  one_by_one.threads(threads);
  auto at_once = one_by_one, by_run = one_by_one;
  const std::uint64_t start = test::state_digest(one_by_one);
  for (int k = 0; k < 150; ++k) one_by_one.step();
  at_once.step(150);
  by_run.run(150 * by_run.time_step());
  INFO("threads = ", threads);
  CHECK(test::state_digest(one_by_one) != start);
  CHECK(test::state_digest(at_once) == test::state_digest(one_by_one));
  CHECK(test::state_digest(by_run) == test::state_digest(one_by_one));
  // The loads the next step starts from are the same too.
  double worst = 0;
  for (std::uint32_t b = 0; b < one_by_one.size(); ++b)
    worst = std::max(worst, (at_once.force({b}) - one_by_one.force({b})).norm());
  CHECK(worst == 0);
  at_once.step(0);  // no step
  CHECK(at_once.steps() == 150);
}

}  // namespace

TEST_CASE(
    "a run whose observers are scheduled calls them at the steps and states of one step at "
    "a time") {
  // The same observers run twice: as they are (scheduled: the run takes the steps between their
  // calls as step(n)), and each wrapped in a lambda, which has no due() and so is called after
  // every step of step(). Both must see the same steps and the same states, to the bit.
  const test::glass_and_wall m;
  using Sim = simulation<test::packed_config<shape::sphere>>;
  struct call {
    std::uint64_t steps;
    std::uint64_t digest;
    bool operator==(const call&) const = default;
  };
  const auto recorder = [](std::vector<call>& calls) {
    return [&calls](const Sim& s) { calls.push_back({s.steps(), test::state_digest(s)}); };
  };
  auto scheduled = test::packed_box<test::packed_config<shape::sphere>>(m);
  auto one_by_one = scheduled;
  const double dt = scheduled.time_step();
  std::vector<call> periodic_a, periodic_b, once_a, once_b;
  auto every_a = every(7 * dt, recorder(periodic_a));
  auto at_a = at(50.5 * dt, recorder(once_a));
  static_assert(scheduled_observer<decltype(every_a), Sim> &&
                scheduled_observer<decltype(at_a), Sim> && scheduled_observer<progress_line, Sim> &&
                scheduled_observer<io::checkpoints<>, Sim>);
  scheduled.run(120 * dt, every_a, at_a);
  auto every_b = every(7 * dt, recorder(periodic_b));
  auto at_b = at(50.5 * dt, recorder(once_b));
  one_by_one.run(
      120 * dt, [&](const Sim& s) { every_b(s); }, [&](const Sim& s) { at_b(s); });
  CHECK(periodic_a.size() == 18);  // t = 0, 7 dt, ..., 119 dt
  CHECK(periodic_a == periodic_b);
  REQUIRE(once_a.size() == 1);
  CHECK(once_a.front().steps == 51);
  CHECK(once_a == once_b);
  CHECK(test::state_digest(scheduled) == test::state_digest(one_by_one));
}

TEST_CASE_TEMPLATE("step(n) takes the steps of n calls of step(), to the bit", Shape, shape::sphere,
                   shape::axisymmetric_clump, shape::clump) {
  for (unsigned threads : {1u, 2u}) {
    check_step_counts<test::packed_config<Shape>>(threads);
#if PEBBLE_HAS_LANES
    check_step_counts<in_lanes<test::packed_config<Shape>>>(threads);
#endif
  }
}

TEST_CASE("run_until stops when the condition holds, or when the time allowed is up") {
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  sim.add_wall(wall::plane{}, m.steel);
  const particle_id p = sim.add(shape::sphere{0.002}, m.glass, {0, 0, 0.01});
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.1 * sim.rayleigh_time_step());
  const auto at_rest = [&](const auto& s) { return observe(s).kinetic_translational < 1e-12; };
  bool bounced = false;
  const auto watch = [&](const auto& s) { bounced = bounced || s.velocity(p).z() > 0; };
  CHECK(sim.run_until([](const auto&) { return false; }, 0.01, watch) == false);
  CHECK(std::abs(sim.time() - 0.01) <= 0.5 * sim.time_step());  // whole steps
  CHECK_FALSE(bounced);                                         // 0.01 s is not enough to fall 8 mm
  CHECK(sim.run_until(at_rest, 1.0, watch));
  CHECK(bounced);
  CHECK(at_rest(sim));
  CHECK(sim.time() < 1.0);
  const auto steps = sim.steps();
  CHECK(sim.run_until(at_rest, 1.0));
  CHECK(sim.steps() == steps);  // already at rest: no step
  CHECK(test::contains(test::message_of<invalid_parameter>([&] { sim.run_until(at_rest, -1.0); }),
                       "run_until: longest = -1"));
}
