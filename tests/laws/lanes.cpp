// The vector path (bundle member vector_contacts, simulation/pair_lanes.hpp) against the scalar
// path for every rolling model and integrator, with the contact law named by PEBBLE_TEST_CONTACT
// (spheres) or with Hertz-Mindlin and the clump shape named by PEBBLE_TEST_SHAPE (this file is
// compiled once per law and per clump shape): the same pour, of bodies of two materials so that
// the lanes meet contacts of different pair constants, run both ways. The lanes compute the scalar
// operations, so in a build without fused multiply-adds (the portable default) the two runs must
// agree to the bit over the whole pour. A build with them may contract the two paths'
// expressions differently (the body passes in lanes among them); the pour then amplifies that
// round-off, the clumps' turning most (measured with -march=native -O3, worst bundle: 9e-12 m
// after 2000 steps; an earlier revision reached 7e-9 m after 4000 and millimetres by the end),
// so there the first 2000 steps are compared, to 1e-10 m.
#ifdef PEBBLE_TEST_SHAPE
#include <pebble/clumps.hpp>
#endif

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <support/policy_product.hpp>
#include <vector>

namespace {

using namespace pebble;

template <class Cfg>
struct in_lanes : Cfg {
  static constexpr bool vector_contacts = true;
};

#ifdef PEBBLE_TEST_SHAPE
using products = test::product_for_shape<shape::PEBBLE_TEST_SHAPE, false>;
constexpr double spacing = 0.016;  // between the bodies' starting points [m]

/// Body i of the pour: three spheres, turned at random.
template <class Sim, class Random>
void add_body(Sim& sim, material_id m, const vec3& x, const vec3& v, const vec3& w, Random& u) {
  const vec3 axis = vec3(u() - 0.5, u() - 0.5, u() - 0.5).normalized();
  const double angle = 6 * u();
  // One shape for every body: a general clump's mass properties take a volume integration.
  if constexpr (std::is_same_v<shape::PEBBLE_TEST_SHAPE, shape::axisymmetric_clump>) {
    static const shape::axisymmetric_clump rod("rod",
                                               {{0, 0.003}, {0.004, 0.004}, {0.008, 0.0025}});
    sim.add(rod, m, x, vec3(Eigen::AngleAxisd(angle, axis) * vec3::UnitX()), v, w);
  } else {
    static const shape::clump ell(
        "ell", {{{0, 0, 0}, 0.003}, {{0.005, 0, 0}, 0.003}, {{0, 0.004, 0.001}, 0.0025}});
    sim.add(ell, m, x, Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)), v, w);
  }
}
#else
using products = test::product_for<contact::PEBBLE_TEST_CONTACT>;
constexpr double spacing = 0.011;

/// Body i of the pour: a sphere of radius 2 to 5 mm.
template <class Sim, class Random>
void add_body(Sim& sim, material_id m, const vec3& x, const vec3& v, const vec3& w, Random& u) {
  sim.add(shape::sphere{0.002 + 0.003 * u()}, m, x, v, w);
}
#endif

struct motion {
  std::vector<vec3> position, velocity, spin;
};

/// 80 bodies of two materials poured into a box, every 500 steps' state.
template <class Cfg>
std::vector<motion> pour(std::size_t& contact_steps) {
  materials mats;
  const material_id a = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  const material_id b = mats.add({.density = 1200, .shear_modulus = 2e7, .poisson_ratio = 0.35});
  const material_id steel =
      mats.add({.density = 7800, .young_modulus = 2.1e11, .poisson_ratio = 0.3});
  mats.pair(a, a, {.restitution = 0.5, .friction = 0.4, .rolling_friction = 0.05});
  mats.pair(a, b, {.restitution = 0.4, .friction = 0.3, .rolling_friction = 0.1});
  mats.pair(b, b, {.restitution = 0.3, .friction = 0.6, .rolling_friction = 0.02});
  mats.pair(a, steel, {.restitution = 0.5, .friction = 0.5, .rolling_friction = 0.05});
  mats.pair(b, steel, {.restitution = 0.5, .friction = 0.5, .rolling_friction = 0.05});
  simulation<Cfg> sim(mats, test::test_law<typename Cfg::contact>());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uniform(0, 1);
  const auto u = [&] { return uniform(rng); };
  for (int i = 0; i < 80; ++i) {
    const vec3 x(spacing * (i % 4), spacing * ((i / 4) % 4), 0.006 + spacing * (i / 16));
    const vec3 v(0.2 * (u() - 0.5), 0.2 * (u() - 0.5), 0), w(0, 0, 20 * (u() - 0.5));
    add_body(sim, i % 3 ? a : b, x, v, w, u);
  }
  const double side = 4 * spacing - 0.004;
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, steel);
  sim.add_wall(wall::plane{{-0.006, 0, 0}, {1, 0, 0}}, steel);
  sim.add_wall(wall::plane{{0, -0.006, 0}, {0, 1, 0}}, steel);
  sim.add_wall(wall::plane{{side, 0, 0}, {-1, 0, 0}}, steel);
  sim.add_wall(wall::plane{{0, side, 0}, {0, -1, 0}}, steel);
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.25 * sim.rayleigh_time_step());
  std::vector<motion> states;
  for (int k = 1; k <= 30000; ++k) {
    sim.step();
    if (k % 500) continue;
    contact_steps += observe(sim).particle_contacts > 20;
    motion m;
    for (std::uint32_t i = 0; i < sim.size(); ++i) {
      m.position.push_back(sim.position({i}));
      m.velocity.push_back(sim.velocity({i}));
      m.spin.push_back(sim.angular_velocity({i}));
    }
    states.push_back(m);
  }
  return states;
}

#ifdef __FMA__
constexpr std::size_t compared_states = 4;  // the first 2000 steps
constexpr double position_tolerance = 1e-10, velocity_tolerance = 1e-7, spin_tolerance = 1e-4;
#else
constexpr std::size_t compared_states = 60;  // all of them, to the bit
constexpr double position_tolerance = 0, velocity_tolerance = 0, spin_tolerance = 0;
#endif

/// The largest difference between two runs' vectors, over every particle and compared state.
template <class Field>
double largest_difference(const std::vector<motion>& a, const std::vector<motion>& b, Field field) {
  double worst = 0;
  for (std::size_t s = 0; s < compared_states; ++s)
    for (std::size_t i = 0; i < (a[s].*field).size(); ++i)
      worst = std::max(worst, ((a[s].*field)[i] - (b[s].*field)[i]).norm());
  return worst;
}

}  // namespace

TEST_CASE_TEMPLATE_DEFINE("the vector path reproduces the scalar path over a pour", Cfg, lanes) {
  static_assert(simulation<in_lanes<Cfg>>::vector_contacts && !simulation<Cfg>::vector_contacts);
  std::size_t scalar_contacts = 0, lane_contacts = 0;
  const auto scalar = pour<Cfg>(scalar_contacts);
  const auto lanes = pour<in_lanes<Cfg>>(lane_contacts);
  REQUIRE(scalar.size() == 60);
  REQUIRE(lanes.size() == 60);
  REQUIRE(scalar_contacts >= 30);  // most saved states have a bed of touching spheres
  const double position = largest_difference(scalar, lanes, &motion::position);
  const double velocity = largest_difference(scalar, lanes, &motion::velocity);
  const double spin = largest_difference(scalar, lanes, &motion::spin);
  CHECK(position <= position_tolerance);
  CHECK(velocity <= velocity_tolerance);
  CHECK(spin <= spin_tolerance);
  MESSAGE("largest differences over ", compared_states * 500, " steps: position ", position,
          " m, velocity ", velocity, " m/s, spin ", spin, " rad/s");
}
TEST_CASE_TEMPLATE_APPLY(lanes, products);
