// Clumps in contact: a one-element clump is a sphere, loads are summed onto the body about its
// centre of mass, elements of one body never touch each other.
#include <pebble/clumps.hpp>

#include <doctest/doctest.h>

#include <random>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <support/errors.hpp>
#include <support/scenes.hpp>

namespace {

using namespace pebble;
using quaternion = Eigen::Quaterniond;

struct state_record {
  std::vector<vec3> x, v, w;
};

template <class Sim>
state_record record(const Sim& sim) {
  state_record r;
  for (std::uint32_t i = 0; i < sim.size(); ++i) {
    r.x.push_back(sim.position({i}));
    r.v.push_back(sim.velocity({i}));
    r.w.push_back(sim.angular_velocity({i}));
  }
  return r;
}

/// Largest difference of two records relative to the scale of each field.
double largest_difference(const state_record& a, const state_record& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    worst = std::max(worst, (a.x[i] - b.x[i]).norm() / std::max(a.x[i].norm(), 1e-3));
    worst = std::max(worst, (a.v[i] - b.v[i]).norm() / std::max(a.v[i].norm(), 1e-3));
    worst = std::max(worst, (a.w[i] - b.w[i]).norm() / std::max(a.w[i].norm(), 1e-1));
  }
  return worst;
}

/// Adds a body at x: a sphere, or a one-element clump of the same radius.
template <class Sim>
void add_ball(Sim& sim, double r, material_id m, const vec3& x, const vec3& v, const vec3& w) {
  using shape_type = typename Sim::shape_type;
  if constexpr (std::is_same_v<shape_type, shape::sphere>)
    sim.add(shape::sphere{r}, m, x, v, w);
  else if constexpr (std::is_same_v<shape_type, shape::axisymmetric_clump>)
    sim.add(shape::axisymmetric_clump("ball", {{0, r}}), m, x, vec3(0.3, -0.2, 0.9), v, w);
  else
    sim.add(shape::clump("ball", {{vec3(0.1, 0.2, 0.3), r}}), m, x,
            quaternion(Eigen::AngleAxisd(0.4, vec3::UnitY())), v, w);
}

/// A bed of 36 balls (two sizes) stacked with 0.1 mm gaps, settling under gravity with friction.
/// (No rolling model: RVD's torque direction jumps when a spin passes through zero, which
/// turns a last-bit difference into a different torque at once.)
template <class Shape>
state_record bed(int steps) {
  const test::glass_and_wall m;
  simulation<test::shaped<Shape>> sim(m.mats);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 36; ++i)
    add_ball(sim, i % 2 ? 0.0048 : 0.005, m.glass,
             vec3(0.0101 * (i % 4), 0.0101 * ((i / 4) % 3), 0.00505 + 0.0101 * (i / 12)),
             vec3(0.02 * u(rng), 0.02 * u(rng), 0), vec3(2 * u(rng), 2 * u(rng), 2 * u(rng)));
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, m.steel);
  sim.add_wall(wall::plane{{-0.005, 0, 0}, {1, 0, 0}}, m.steel);
  sim.add_wall(wall::plane{{0, -0.005, 0}, {0, 1, 0}}, m.steel);
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.1 * sim.rayleigh_time_step());
  for (int k = 0; k < steps; ++k) sim.step();
  REQUIRE(observe(sim).particle_contacts >= 12);  // 16 at 4000 steps: resting on each other
  return record(sim);
}

/// One ball thrown spinning at the floor at 45 degrees: sliding, then rolling against RVD.
template <class Shape>
state_record impact() {
  const test::glass_and_wall m;
  simulation<test::shaped<Shape, integrate::rotation::splitting, false, rolling::rvd>> sim(m.mats);
  add_ball(sim, 0.005, m.glass, vec3(0, 0, 0.0051), vec3(0.5, 0.2, -0.5), vec3(10, -30, 5));
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, m.steel);
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.05 * sim.rayleigh_time_step());
  std::size_t touching = 0;
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    touching += observe(sim).wall_contacts;
  }
  REQUIRE(touching > 50);  // it did hit the floor
  return record(sim);
}

}  // namespace

TEST_CASE("a one-element clump moves like the sphere it is, in an oblique impact and in a bed") {
  // Round-off only: w = I^-1 L with an isotropic inertia is w to the last bits. In a bed the
  // contacts amplify a difference of one ulp exponentially (here about tenfold every 2000
  // steps: 3e-12 after 2000, 3e-11 after 4000), so the bed is compared after 4000 steps, when
  // the columns rest on each other and on the floor.
  CHECK(largest_difference(impact<shape::sphere>(), impact<shape::axisymmetric_clump>()) < 1e-13);
  CHECK(largest_difference(impact<shape::sphere>(), impact<shape::clump>()) < 1e-13);
  const auto spheres = bed<shape::sphere>(4000);
  CHECK(largest_difference(spheres, bed<shape::axisymmetric_clump>(4000)) < 1e-9);
  CHECK(largest_difference(spheres, bed<shape::clump>(4000)) < 1e-9);
}

TEST_CASE("clump loads are summed onto the body about its centre of mass") {
  const test::glass_and_wall m({.restitution = 0.5, .friction = 0.5},
                               {.restitution = 0.5, .friction = 0.5});
  simulation<test::shaped<shape::clump>> sim(m.mats);
  // An L of three elements resting on the floor with its long arm along x: the floor pushes up
  // on the elements, gravity pulls at the centre of mass, the body comes to rest.
  const shape::clump ell("ell",
                         {{{0, 0, 0}, 0.005}, {{0.008, 0, 0}, 0.005}, {{0, 0.008, 0}, 0.005}});
  sim.add(ell, m.glass, vec3(0, 0, 0.0052), quaternion::Identity());
  sim.add_wall(wall::plane{{-1, -1, 0}, {0, 0, 1}}, m.steel);
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  while (sim.time() < 0.3) sim.step();
  const double weight = sim.mass({0}) * 9.81;
  CHECK(sim.force({0}).z() == pebble::test::relative(weight, 1e-4));
  CHECK(sim.torque({0}).norm() < 1e-6 * weight * 0.01);
  CHECK(sim.angular_velocity({0}).norm() < 1e-4);
  // Every element rests on the floor.
  CHECK(observe(sim).wall_contacts == 3);
}

TEST_CASE("elements of one body never touch each other") {
  const test::glass_and_wall m;
  simulation<test::shaped<shape::axisymmetric_clump>> sim(m.mats);
  const shape::axisymmetric_clump rod("rod", {{0, 0.005}, {0.004, 0.005}, {0.008, 0.005}});
  sim.add(rod, m.glass, vec3::Zero(), vec3::UnitX(), vec3(1, 0, 0), vec3(0, 0, 30));
  sim.time_step(1e-6);
  sim.update_loads();
  CHECK(sim.force({0}).norm() == 0.0);
  CHECK(sim.torque({0}).norm() == 0.0);
  CHECK(observe(sim).particle_contacts == 0);
  // Two rods crossing do touch.
  sim.add(rod, m.glass, vec3(0.004, 0.0135, 0), vec3::UnitY());
  sim.step();
  CHECK(observe(sim).particle_contacts > 0);
  CHECK(sim.force({0}).y() < 0);  // pushed apart
}

TEST_CASE("clump orientations and positions are checked") {
  const test::glass_and_wall m;
  simulation<test::shaped<shape::axisymmetric_clump>> sim(m.mats);
  const shape::axisymmetric_clump rod("rod", {{0, 0.005}, {0.004, 0.005}});
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, m.steel);
  const auto message = [](auto&& f) { return test::message_of(f); };
  CHECK(message([&] {
          sim.add(rod, m.glass, vec3(0, 0, 0.1), vec3::Zero());
        }).find("add: axisymmetric_clump 'rod' #0 axis has length 0; allowed range (0, inf)") == 0);
  // Upright at z = 0.004: the lower element's centre is below the floor.
  CHECK(message([&] {
          sim.add(rod, m.glass, vec3(0, 0, 0.001), vec3::UnitZ());
        }).find("overlaps plane wall #0") != std::string::npos);
  simulation<test::shaped<shape::clump>> general(m.mats);
  const shape::clump pair("pair", {{{0, 0, 0}, 0.005}, {{0.004, 0, 0}, 0.005}});
  CHECK(message([&] {
          general.add(pair, m.glass, vec3::Zero(), quaternion(0, 0, 0, 0));
        }).find("orientation quaternion has norm 0") != std::string::npos);
  const auto id = general.add(pair, m.glass, vec3::Zero(), quaternion(2, 0, 0, 0));
  CHECK(general.orientation(id).norm() == doctest::Approx(1.0));
}
