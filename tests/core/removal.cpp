// Particles out: removal keeps the others' numbers, states and contact histories (a sphere
// rolling down an incline follows the same trajectory to the bit whether or not a particle far
// from it is removed mid-run), clumps keep their elements, a sink below a plane takes exactly
// the particles that fell through it by free-fall kinematics, trim() cuts a lattice at a height,
// and at(t, action) opens a gate at t after which a sphere falls freely.
#include <pebble/clumps.hpp>
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <support/errors.hpp>
#include <support/scenes.hpp>
#include <vector>

using namespace pebble;

namespace {

struct disc_config : test::bundle<> {
  using walls = pebble::walls<wall::plane, wall::disc>;
};

constexpr double g = 9.81;

}  // namespace

TEST_CASE("removing a particle leaves the others' numbers, states and contact histories") {
  const test::glass_and_wall m;
  const double theta = 0.3, r = 0.005, dt = 2e-6;
  const auto scene = [&](bool with_far_particle) {
    auto sim = std::make_unique<simulation<test::bundle<>>>(m.mats);
    sim->gravity({g * std::sin(theta), 0, -g * std::cos(theta)});  // an incline along +x
    sim->add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, m.steel);
    sim->time_step(dt);
    sim->sort_interval(1);  // re-store the bodies at every build: slots move
    sim->add(shape::sphere{r}, m.glass, {0, 0, r});
    if (with_far_particle) sim->add(shape::sphere{r}, m.glass, {-0.5, 0.5, r});
    sim->add(shape::sphere{r}, m.glass, {0, 0.2, r});
    return sim;
  };
  auto kept = scene(true);
  auto never = scene(false);
  kept->run(0.02);
  never->run(0.02);
  const particle_id far{1};
  const double far_mass = kept->mass(far);
  const removed_particles out =
      kept->remove_particles([&](const auto&, particle_id p) { return p == far; });
  CHECK(out.count == 1);
  CHECK(out.mass == far_mass);
  CHECK(kept->size() == 2);
  CHECK_FALSE(kept->contains(far));
  CHECK(test::contains(test::message_of([&] { (void)kept->position(far); }),
                       "particle #1 has been removed"));
  std::vector<particle_id> listed(kept->particles().begin(), kept->particles().end());
  CHECK(listed == std::vector<particle_id>{{0}, {2}});
  kept->run(0.03);
  never->run(0.03);
  // The rolling spheres' tangential springs carry the friction that makes them roll: had the
  // removal dropped their histories, the next steps would slide them (by 1e-5 of the speed).
  // Equal up to round-off, not to the bit: a scene change re-evaluates the loads at the current
  // velocities, where the step had left those of its predicted ones.
  const auto close = [](const vec3& a, const vec3& b) {
    return (a - b).norm() <= 1e-10 * std::max(1e-3, b.norm());
  };
  for (const auto& [a, b] :
       {std::pair{particle_id{0}, particle_id{0}}, {particle_id{2}, particle_id{1}}}) {
    CHECK(close(kept->position(a), never->position(b)));
    CHECK(close(kept->velocity(a), never->velocity(b)));
    CHECK(close(kept->angular_velocity(a), never->angular_velocity(b)));
  }
  // Rolling without slip: a = 5/7 g sin(theta) along the incline after the first contact.
  CHECK(kept->velocity({0}).x() ==
        pebble::test::relative(5.0 / 7 * g * std::sin(theta) * 0.05, 2e-3));
  // A new particle gets a new number, never a removed one's.
  CHECK(kept->add(shape::sphere{r}, m.glass, {0.3, 0.3, r}) == particle_id{3});
}

TEST_CASE("removed clumps take their elements; the others keep theirs") {
  const test::glass_and_wall m;
  simulation<test::shaped<shape::clump>> sim(m.mats);
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, m.steel);
  sim.time_step(1e-6);
  sim.sort_interval(1);
  sim.gravity({0, 0, -g});
  insert::random_stream random(3);
  const shape::clump pair("pair", {{{0, 0, 0}, 1e-3}, {{1.2e-3, 0, 0}, 0.6e-3}});
  insert::fill(sim, insert::box_region{{0, 0, 0}, {0.01, 0.01, 0.01}},
               insert::clump_sizes<shape::clump>{
                   pair, insert::size_distribution::single(std::cbrt(6 * pair.volume() / M_PI))},
               m.glass, insert::fill_target::count(40), random);
  sim.run(2e-3);
  using elements = std::vector<std::pair<vec3, double>>;
  const auto elements_of = [&](particle_id p) {
    const auto& b = sim.bodies();
    const std::uint32_t s = sim.slot_of(p);
    elements out;
    for (std::uint32_t e = b.first_element(s); e < b.first_element(s + 1); ++e)
      out.emplace_back(b.element_positions()[e], b.element_radii()[e]);
    return out;
  };
  std::map<std::uint32_t, elements> before;
  for (const particle_id p : sim.particles()) before[p.index] = elements_of(p);
  const auto out =
      sim.remove_particles([](const auto&, particle_id p) { return p.index % 3 == 0; });
  CHECK(out.count == 14);
  CHECK(sim.size() == 26);
  CHECK(sim.bodies().element_positions().size() == 52);
  for (const particle_id p : sim.particles()) {
    CHECK(p.index % 3 != 0);
    CHECK(elements_of(p) == before[p.index]);
  }
  sim.threads(2);  // the work is shared out again over what is left
  sim.run(1e-3);   // the lists are rebuilt over what is left
  CHECK(sim.size() == 26);
  sim.remove_particles([](const auto&, particle_id p) { return p.index % 3 == 1; });
  sim.run(1e-3);  // removed between steps of a two-thread run
  CHECK(sim.size() == 13);
}

TEST_CASE("a sink below a plane takes exactly the particles that fell through it") {
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  sim.gravity({0, 0, -g});
  sim.time_step(2e-6);
  const double T = 0.1, r = 1e-3;
  std::size_t expected = 0;
  double expected_mass = 0;
  for (int k = 0; k < 20; ++k) {
    // Heights 0.5 mm off the grid of fall depths g t^2 / 2, so that no centre is at the plane
    // within a step of t = T.
    const double h = 0.0035 + 0.005 * k;
    const particle_id p = sim.add(shape::sphere{r}, m.glass, {0.01 * k, 0, h});
    if (h < 0.5 * g * T * T) {
      ++expected;
      expected_mass += sim.mass(p);
    }
  }
  insert::sink drain(insert::below_plane{{0, 0, 0}, {0, 0, 1}});
  sim.run(T, drain);
  CHECK(expected == 10);  // h < 49.05 mm
  CHECK(drain.removed().count == expected);
  CHECK(drain.removed().mass == pebble::test::relative(expected_mass, 1e-12));
  CHECK(sim.size() == 20 - expected);
  for (const particle_id p : sim.particles()) CHECK(sim.position(p).z() >= 0);
  CHECK(test::contains(test::message_of([] {
                         insert::sink bad(insert::below_plane{{0, 0, 0}, {0, 0, 0}});
                       }),
                       "sink: criterion: normal has length 0"));
}

TEST_CASE("trim cuts a bed at a height; outside and inside regions remove what they say") {
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  const double r = 1e-3;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 10; ++k) sim.add(shape::sphere{r}, m.glass, {2 * r * i, 0, r + 2 * r * k});
  const auto cut = insert::trim(sim, 0.0125);  // centres at 1, 3, ..., 19 mm: keeps 1..11 mm
  CHECK(cut.count == 4 * 4);
  CHECK(sim.size() == 24);
  for (const particle_id p : sim.particles()) CHECK(sim.position(p).z() < 0.0125);
  const auto left = insert::remove_where(
      sim, insert::outside<insert::box_region>{{{-1, -1, -1}, {0.003, 1, 1}}});  // x > 3 mm
  CHECK(left.count == 12);
  const auto core = insert::remove_where(
      sim, insert::inside<insert::box_region>{{{-1, -1, 0.004}, {1, 1, 0.008}}});  // 5, 7 mm
  CHECK(core.count == 4);
  CHECK(sim.size() == 8);
}

TEST_CASE("at(t, action) opens a gate at t; the sphere then falls freely") {
  const test::glass_and_wall m;
  simulation<disc_config> sim(m.mats);
  sim.gravity({0, 0, -g});
  const double dt = 2e-6, r = 1e-3;
  sim.time_step(dt);
  const auto gate =
      sim.add_wall(wall::disc{.centre = {0, 0, 0}, .normal = {0, 0, 1}, .radius = 0.01}, m.steel);
  const particle_id p = sim.add(shape::sphere{r}, m.glass, {0, 0, r});
  double opened_at = -1;
  auto open = at(0.05, [&](auto& s) {
    s.set_wall_enabled(gate, false);
    opened_at = s.time();
  });
  sim.run(0.05, open);  // settles on the gate, which opens at the last observer call
  CHECK(open.done());
  CHECK(opened_at == pebble::test::relative(0.05, 1e-12));
  const double z0 = sim.position(p).z(), v0 = sim.velocity(p).z();
  CHECK(std::abs(v0) < 1e-3);  // at rest on the gate
  sim.run(0.05, open);         // already done: not called again
  const double t = 0.05;
  CHECK(sim.position(p).z() == pebble::test::relative(z0 + v0 * t - 0.5 * g * t * t, 1e-9));
}
