// A rolling model added as docs/adding-a-policy.md says (one header, nothing else edited) runs in
// a simulator: a sphere spinning on a frictionless rigid plane about a horizontal axis swings
// back and forth on the rolling spring, I theta'' = -k_r theta with k_r = ratio E* R^3 (R* = R
// against a plane), so w(t) = w0 cos(W t), W = sqrt(k_r / I); and, written over its number type,
// it runs in the vector path of the pair contacts as in the scalar one.
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <policy/rolling_spring.hpp>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <type_traits>
#include <vector>

using namespace pebble;

TEST_CASE("a rolling model with its own stiffness and history, added without core edits") {
  static_assert(rolling::RollingModel<rolling::spring>);
  materials mats;
  const auto glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  const auto rigid = mats.add_rigid();
  mats.pair(glass, glass, {.restitution = 0.5});
  mats.pair(glass, rigid, {.restitution = 0.5, .friction = 0, .rolling_friction = 100});
  const double r = 0.005, w0 = 1.0, ratio = 0.01;
  simulation<test::bundle<contact::hertz_mindlin, rolling::spring>> sim(
      mats, {}, rolling::spring{.stiffness_ratio = ratio});
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, rigid);
  const double mass = 2500 * 4.0 / 3.0 * M_PI * r * r * r, inertia = 0.4 * mass * r * r;
  const double e_star = mats[glass].young_modulus / (1 - 0.09);
  // Resting at its static overlap under gravity, spinning about x.
  const double rest = std::pow(3 * mass * 9.81 / (4 * e_star * std::sqrt(r)), 2.0 / 3.0);
  sim.add(shape::sphere{r}, glass, {0, 0, r - rest}, vec3::Zero(), {w0, 0, 0});
  sim.gravity({0, 0, -9.81});
  const double omega = std::sqrt(ratio * e_star * r * r * r / inertia);
  const double period = 2 * M_PI / omega;
  const int steps = 2000;
  sim.time_step(period / steps);
  sim.on_warning([](const std::string&) {});
  CHECK(sim.pairs()(glass, rigid).rolling.modulus == doctest::Approx(ratio * e_star));
  double largest_error = 0;
  for (int k = 1; k <= steps; ++k) {
    sim.step();
    largest_error = std::max(
        largest_error, std::abs(sim.angular_velocity({0}).x() - w0 * std::cos(omega * sim.time())));
  }
  CHECK(largest_error < 2e-3 * w0);
  CHECK(sim.angular_velocity({0}).x() == pebble::test::relative(w0, 2e-3));  // a whole period
}

namespace {
struct spring_in_lanes
    : pebble::test::bundle<pebble::contact::hertz_mindlin, pebble::rolling::spring> {
  static constexpr bool vector_contacts = true;
};
}  // namespace

TEST_CASE("the added rolling model runs in lanes as written") {
  // Two spheres pressed together, spinning against each other: the spring winds up, caps and
  // unwinds. The pair contact is evaluated by the vector path in one run and by the scalar path
  // in the other; without fused multiply-adds (the portable build) they agree to the bit.
  const auto spins = [](auto tag) {
    using sim_type = simulation<typename decltype(tag)::type>;
    materials mats;
    const auto glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
    mats.pair(glass, glass, {.restitution = 0.5, .friction = 0.5, .rolling_friction = 0.05});
    sim_type sim(mats, {}, rolling::spring{.stiffness_ratio = 0.01});
    sim.add(shape::sphere{0.005}, glass, {0, 0, 0}, vec3::Zero(), {5, 0, 0});
    sim.add(shape::sphere{0.004}, glass, {0, 0, 0.00898}, vec3::Zero(), {-3, 2, 0});
    sim.time_step(0.05 * sim.rayleigh_time_step());
    std::vector<vec3> w;
    for (int k = 0; k < 4000; ++k) {
      sim.step();
      if (k % 100 == 0) w.push_back(sim.angular_velocity({0}));
    }
    return w;
  };
  const auto scalar =
      spins(std::type_identity<test::bundle<contact::hertz_mindlin, rolling::spring>>{});
  const auto lanes = spins(std::type_identity<spring_in_lanes>{});
  REQUIRE(scalar.size() == lanes.size());
  CHECK(std::abs(scalar.back().x() - 5) > 0.1);  // the spring has turned the sphere
#ifdef __FMA__
  const double tolerance = 1e-9;  // [rad/s]
#else
  const double tolerance = 0;
#endif
  for (std::size_t k = 0; k < scalar.size(); ++k) CHECK((scalar[k] - lanes[k]).norm() <= tolerance);
}
