// The hand-written benchmark baseline must compute what the composed simulator computes, or the
// zero-overhead comparison means nothing: both run the same poured scene and must agree.
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <baseline/hertz_bed.hpp>
#include <random>
#include <support/scenes.hpp>

namespace {

using namespace pebble;

struct in_lanes : test::bundle<> {
  static constexpr bool vector_contacts = true;
};

/// The pour run by the composed simulator of bundle Cfg and by the baseline, the pair contacts of
/// both in lanes or of both one at a time.
template <class Cfg>
void check_baseline_matches() {
  const test::glass_and_wall m({.restitution = 0.5, .friction = 0.4},
                               {.restitution = 0.3, .friction = 0.6});
  simulation<Cfg> sim(m.mats);
  const double box = 0.06;
  const std::vector<bench::hertz_baseline::plane> walls{{{0, 0, 0}, {0, 0, 1}},
                                                        {{0, 0, 0}, {1, 0, 0}},
                                                        {{box, 0, 0}, {-1, 0, 0}},
                                                        {{0, 0, 0}, {0, 1, 0}},
                                                        {{0, box, 0}, {0, -1, 0}}};
  for (const auto& w : walls) sim.add_wall(wall::plane{w.point, w.normal}, m.steel);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<vec3> x;
  std::vector<double> r;
  for (int i = 0; i < 150; ++i) {
    x.emplace_back(0.006 + 0.0095 * (i % 5) + 0.001 * u(rng),
                   0.006 + 0.0095 * ((i / 5) % 5) + 0.001 * u(rng), 0.006 + 0.0095 * (i / 25));
    r.push_back(0.0045 + 0.0004 * u(rng));
    sim.add(shape::sphere{r.back()}, m.glass, x.back());
  }
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(0.001);
  sim.sort_interval(0);  // the baseline keeps the bodies in the order they were given
  const auto& pp = sim.pairs()(m.glass.index, m.glass.index);
  const auto& pw = sim.pairs()(m.glass.index, m.steel.index);
  bench::hertz_baseline base(x, r, 2500, bench::hertz_baseline::constants_of(pp.contact),
                             bench::hertz_baseline::constants_of(pw.contact), walls, sim.gravity(),
                             sim.time_step(), sim.skin(), Cfg::vector_contacts);
  std::size_t touching_steps = 0;
  int first_difference = -1;
  for (int k = 1; k <= 12000 && first_difference < 0; ++k) {
    sim.step();
    base.step();
    touching_steps += base.touching() > 50;
    for (std::uint32_t i = 0; i < sim.size(); ++i)
      if (sim.position({i}) != base.positions()[i] || sim.velocity({i}) != base.velocities()[i] ||
          sim.angular_velocity({i}) != base.angular_velocities()[i])
        first_difference = k;
  }
  REQUIRE(touching_steps > 3000);  // a pour with many contacts, not free fall
  // Same arithmetic in the same order: the trajectories agree to the last bit at every step,
  // and so do the loads on the walls. (In lanes, the hand-written and the composed code may be
  // contracted into fused multiply-adds differently where the build has them; this suite runs
  // in the portable build, which has none.)
  CHECK(first_difference == -1);
  for (std::uint32_t k = 0; k < walls.size(); ++k) {
    CHECK(sim.wall_force(wall_id<wall::plane>{k}) == base.wall_force(k));
    CHECK(sim.wall_torque(wall_id<wall::plane>{k}, vec3::Zero()) == base.wall_torque(k));
  }
  CHECK(base.wall_force(0).z() < 0);  // the floor carries the bed
}

}  // namespace

TEST_CASE("the hand-written Hertz-Mindlin baseline reproduces the composed simulator") {
  check_baseline_matches<test::bundle<>>();
}

TEST_CASE("the hand-written vector baseline reproduces the composed vector simulator") {
  check_baseline_matches<in_lanes>();
}
