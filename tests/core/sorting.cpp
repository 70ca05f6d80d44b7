// Spatial sorting of the bodies: re-storing them changes no particle's motion (the runs with
// and without sorting agree up to the order of floating-point additions, contact histories
// included), the storage after a sort is in slabs across the longest axis, and everything that
// names a particle (accessors, contact views, error messages, new particles) names it by the
// index add() returned.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <support/errors.hpp>
#include <support/ledger_run.hpp>
#include <support/packed_box.hpp>
#include <support/scenes.hpp>
#include <utility>

namespace {

using namespace pebble;

/// 12 x 3 x 5 bodies added layer by layer: the box is longest in x, so a sort stores them in
/// slabs across x, far from the order they were added in.
template <class Shape>
simulation<test::packed_config<Shape>> wide_box(const test::glass_and_wall& m,
                                                std::uint64_t sort_interval) {
  auto sim = test::packed_box<test::packed_config<Shape>>(m, {12, 3, 5});
  sim.sort_interval(sort_interval);
  return sim;
}

template <class Sim>
std::size_t moved_slots(const Sim& sim) {
  std::size_t moved = 0;
  for (const particle_id p : sim.particles()) moved += sim.slot_of(p) != p.index;
  return moved;
}

template <class Sim>
std::set<std::pair<particle_id, particle_id>> touching(const Sim& sim) {
  std::set<std::pair<particle_id, particle_id>> out;
  sim.for_each_contact([&](const contact_view& c) {  // a pair's sides follow the storage order
    out.emplace(std::min(c.particle_i, c.particle_j), std::max(c.particle_i, c.particle_j));
  });
  return out;
}

}  // namespace

TEST_CASE_TEMPLATE("sorting the bodies changes no particle's motion", Shape, shape::sphere,
                   shape::axisymmetric_clump, shape::clump) {
  // Spheres are compared from the start, when 600 contacts press the lattice apart; clumps,
  // whose lattice is looser, once they have fallen into a heap of more than 100 contacts, while
  // it still moves. The copy is sorted at its next list build, with every one of those contacts
  // live, and every 20 steps after that.
  const test::glass_and_wall m;
  auto kept = wide_box<Shape>(m, 0);
  while (touching(kept).size() <= 100 && kept.steps() < 30000) kept.run(500 * kept.time_step());
  // A heap at rest rebuilds its lists rarely: a thin skin makes the creep rebuild them.
  if (!std::is_same_v<Shape, shape::sphere>) kept.skin(0.02 * kept.skin());
  kept.update_loads();
  REQUIRE(touching(kept).size() > 100);
  // Sorted on one thread, and on two (whose shares are split again after every sort).
  auto sorted = kept, sorted_on_two = kept;
  sorted.sort_interval(20);
  sorted_on_two.sort_interval(20);
  sorted_on_two.threads(2);
  const std::uint64_t builds = kept.list_builds();
  for (int k = 0; k < 400; ++k) {
    kept.step();
    sorted.step();
    sorted_on_two.step();
  }
  REQUIRE(kept.list_builds() > builds + 5);  // the sort runs at builds: several, with contacts
  CHECK(moved_slots(kept) == 0);
  for (const auto* run : {&sorted, &sorted_on_two}) {
    CAPTURE(run->threads());
    CHECK(run->list_builds() == kept.list_builds());
    CHECK(moved_slots(*run) > run->size() / 2);
    // The same contacts, named by particle index.
    CHECK(touching(*run) == touching(kept));
    // Bounds as for threads (tests/core/threads.cpp): round-off only. A contact history lost
    // or not mirrored in a sort changes the tangential forces at once, by far more.
    double worst_position = 0, worst_velocity = 0, worst_spin = 0;
    for (const particle_id p : kept.particles()) {
      worst_position = std::max(worst_position, (run->position(p) - kept.position(p)).norm());
      worst_velocity = std::max(worst_velocity, (run->velocity(p) - kept.velocity(p)).norm());
      worst_spin = std::max(worst_spin, (run->angular_velocity(p) - kept.angular_velocity(p)).norm());
    }
    MESSAGE(Shape::name, ", ", run->threads(), " thread(s): ", touching(kept).size(),
            " touching pairs; largest differences ", worst_position, " m, ", worst_velocity,
            " m/s, ", worst_spin, " rad/s");
    CHECK(worst_position <= 1e-9 * 0.004);
    CHECK(worst_velocity <= 1e-9);
    CHECK(worst_spin <= 1e-6);
  }
}

TEST_CASE_TEMPLATE("the energy ledger balances across sorts", Integrator,
                   integrate::velocity_verlet, integrate::symplectic_euler) {
  // The ledger's contact records name bodies by slot; a sort between recording a contact and
  // accounting its work would charge it to the wrong bodies' velocities.
  const test::glass_and_wall m;
  auto sim = test::packed_box<test::packed_config<shape::clump, Integrator, true>>(m);
  sim.sort_interval(1);
  const std::uint64_t builds = sim.list_builds();
  const test::ledger_run r = test::run_with_ledger(sim, 500);
  REQUIRE(sim.list_builds() > builds + 5);  // a sort at every one of them
  REQUIRE(r.contact_steps > 400);
  // Seen 147 of 360: the 6 x 6 x 10 box is taller than wide, near the order of insertion.
  REQUIRE(moved_slots(sim) > sim.size() / 4);
  // The bounds of tests/laws/ledger.hpp.
  CHECK(r.worst_imbalance <= 1e-12 * r.largest_work);
  CHECK(r.least_damping >= -1e-12 * r.largest_work);
}

TEST_CASE("after a sort the bodies are stored in slabs across the longest axis") {
  const test::glass_and_wall m;
  auto sim = wide_box<shape::sphere>(m, 1000);
  sim.update_loads();  // the first build sorts
  const auto& stored = sim.bodies();
  double lowest = INFINITY, largest_radius = 0;
  for (std::uint32_t s = 0; s < stored.size(); ++s) {
    lowest = std::min(lowest, stored.position[s].x());
    largest_radius = std::max(largest_radius, stored.radius[s]);
  }
  const double cell = 2 * largest_radius + sim.skin();  // the neighbour grid's cell
  int slab = 0;
  bool ordered = true;
  for (std::uint32_t s = 0; s < stored.size(); ++s) {
    const int here = static_cast<int>((stored.position[s].x() - lowest) / cell);
    ordered = ordered && here >= slab;
    slab = here;
    ordered = ordered && sim.particle_at(s).index < sim.size() && sim.slot_of(sim.particle_at(s)) == s;
  }
  CHECK(ordered);
  CHECK(slab >= 5);  // 12 lattice columns of 7.6 mm in cells of 9.6 mm
}

TEST_CASE("particles keep their index through sorts: accessors, new particles, errors") {
  const test::glass_and_wall m;
  auto sim = wide_box<shape::sphere>(m, 1);
  sim.update_loads();
  const particle_id moved = [&] {
    for (const particle_id p : sim.particles())
      if (sim.slot_of(p) != p.index) return p;
    return particle_id{};
  }();
  REQUIRE(sim.slot_of(moved) != moved.index);
  CHECK(sim.bodies().position[sim.slot_of(moved)] == sim.position(moved));
  SUBCASE("a particle added after a sort takes the next index") {
    const auto n = static_cast<std::uint32_t>(sim.size());
    const vec3 x(0.05, 0.01, 0.08);
    CHECK(sim.add(shape::sphere{0.003}, m.glass, x) == particle_id{n});
    CHECK(sim.position({n}) == x);
    sim.step();  // sorts again with the newcomer
    CHECK(sim.radius({n}) == 0.003);
    CHECK(sim.position({n}).z() < x.z());
  }
  SUBCASE("a non-finite particle is named by its index") {
    // Apart, added against the sort's order: particle i is stored at slot 9 - i.
    simulation<test::packed_config<shape::sphere>> line(m.mats);
    for (int i = 0; i < 10; ++i) line.add(shape::sphere{0.004}, m.glass, {0.1 * (9 - i), 0, 0.1});
    line.sort_interval(1);
    line.time_step(1e-5);
    line.step();
    REQUIRE(line.slot_of({3}) == 6);
    line.set_velocity({3}, {0, 0, 1e308});
    line.on_warning([](const std::string&) {});
    line.time_step(1e3);
    CHECK(test::contains(test::message_of<simulation_error>([&] { line.step(); }),
                         "the state of particle #3 became non-finite"));
  }
  SUBCASE("a runaway overlap names the same particles with and without sorting") {
    auto kept = wide_box<shape::sphere>(m, 0);
    const auto failing = [&](auto& s) {
      s.set_velocity(moved, {0, 0, -200});
      return test::message_of<simulation_error>([&] { s.run(200 * s.time_step()); });
    };
    // The overlap's last digit may differ (the sums ran in another order); the names may not.
    const auto names = [](const std::string& message) {
      return message.substr(0, message.find(" by "));
    };
    const std::string message = failing(kept);
    CHECK(test::contains(message, "particle #" + std::to_string(moved.index)));
    CHECK(names(failing(sim)) == names(message));
  }
  SUBCASE("slots outside the store are refused") {
    CHECK(test::contains(test::message_of([&] { (void)sim.particle_at(180); }),
                         "particle_at: slot 180 is outside the allowed range [0, 180)"));
    CHECK(test::contains(test::message_of([&] { (void)sim.slot_of({180}); }),
                         "particle index 180 is outside the allowed range [0, 180)"));
  }
}
