// An elastic sticking contact against its exact solution: a sphere resting on a rigid plane
// under gravity (normal force in equilibrium, e = 1, friction far above what the contact needs)
// is given a small tangential velocity v0 and rocks in stick. With the slip velocity
// u = v - a w (a = R - delta/2 the lever arm) and the spring xi' = u, m v' = -k_t xi and
// I w' = a k_t xi, so xi'' = -W^2 xi with W^2 = k_t (1/m + a^2/I):
//   xi = v0/W sin(W t),  v = v0 - k_t v0 / (m W^2) (1 - cos(W t)).
// The spring is a position of the system: it must advance with the velocity that moves the
// positions for an integrator to keep its order, and the energy
// m v^2/2 + I w^2/2 + k_t xi^2/2 is then conserved to the integrator's order.
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <support/approx.hpp>
#include <support/bundle.hpp>

namespace {

using namespace pebble;

constexpr double r = 0.005, density = 2500, g = 9.81, v0 = 1e-4, k_hooke = 1e5;

struct outcome {
  double velocity_error;  ///< max |v - v_exact| / v0 over three periods
  double energy_error;    ///< max |E - E_0| / E_0 over the same
};

/// restitution and dashpot: of Hertz-Mindlin's pair and its tangential dashpot (e = 1 has none).
template <class Contact, class Integrator>
outcome run(double steps_per_period, double restitution = 1, bool dashpot = true) {
  materials mats;
  const auto glass = mats.add({.density = density, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  const auto rigid = mats.add_rigid();
  mats.pair(glass, glass, {.restitution = restitution, .friction = 1});
  mats.pair(glass, rigid, {.restitution = restitution, .friction = 1});
  const resolved_material& m_glass = mats[glass];
  const double mass = density * 4.0 / 3.0 * M_PI * r * r * r, inertia = 0.4 * mass * r * r;
  double rest, k_t;  // static overlap and tangential stiffness
  Contact law;
  if constexpr (std::is_same_v<Contact, contact::hookean>) {
    law = contact::hookean{.normal_stiffness = k_hooke};
    rest = mass * g / k_hooke;
    k_t = 2.0 / 7.0 * k_hooke;
  } else {
    law = contact::hertz_mindlin{.tangential_dashpot = dashpot};
    const double e_star = m_glass.young_modulus / (1 - 0.09);
    const double g_star = m_glass.young_modulus / (2 * (2 - 0.3) * (1 + 0.3));
    rest = std::pow(3 * mass * g / (4 * e_star * std::sqrt(r)), 2.0 / 3.0);
    k_t = 8 * g_star * std::sqrt(r * rest);
  }
  const double arm = r - rest / 2;
  const double omega = std::sqrt(k_t * (1 / mass + arm * arm / inertia));
  simulation<test::bundle<Contact, rolling::none, Integrator>> sim(mats, law);
  sim.add(shape::sphere{r}, glass, {0, 0, r - rest}, {v0, 0, 0});
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, rigid);
  sim.gravity({0, 0, -g});
  const double period = 2 * M_PI / omega;
  const auto steps = static_cast<int>(std::lround(3 * steps_per_period));
  sim.time_step(3 * period / steps);
  const auto energy = [&] {
    const auto [normal, tangential] = sim.contact_elastic_energy();
    return 0.5 * mass * sim.velocity({0}).squaredNorm() +
           0.5 * inertia * sim.angular_velocity({0}).squaredNorm() + tangential + normal +
           mass * g * sim.position({0}).z();
  };
  const double start =
      0.5 * mass * v0 * v0 + mass * g * (r - rest) +
      (std::is_same_v<Contact, contact::hookean>
           ? 0.5 * k_hooke * rest * rest
           : 8.0 / 15.0 * m_glass.young_modulus / (1 - 0.09) * std::sqrt(r) * std::pow(rest, 2.5));
  const double kinetic = 0.5 * mass * v0 * v0;  // the energy that moves
  outcome out{0, 0};
  for (int n = 1; n <= steps; ++n) {
    sim.step();
    const double t = sim.time();
    const double exact = v0 - k_t * v0 / (mass * omega * omega) * (1 - std::cos(omega * t));
    out.velocity_error = std::max(out.velocity_error, std::abs(sim.velocity({0}).x() - exact) / v0);
    out.energy_error = std::max(out.energy_error, std::abs(energy() - start) / kinetic);
  }
  return out;
}

}  // namespace

TEST_CASE_TEMPLATE("an elastic sticking contact converges at the integrator's order", Contact,
                   contact::hookean, contact::hertz_mindlin) {
  SUBCASE("velocity_verlet: velocity and energy errors of order 2") {
    const outcome coarse = run<Contact, integrate::velocity_verlet>(100);
    const outcome fine = run<Contact, integrate::velocity_verlet>(200);
    const double order = std::log2(coarse.velocity_error / fine.velocity_error);
    const double energy_order = std::log2(coarse.energy_error / fine.energy_error);
    CAPTURE(coarse.velocity_error);
    CAPTURE(coarse.energy_error);
    CHECK(order == pebble::test::relative(2, 0.05));        // 2 +- 0.1
    CHECK(energy_order == pebble::test::relative(2, 0.1));  // 2 +- 0.2
    CHECK(coarse.energy_error < 0.01);  // was 13 % with springs advanced by the predicted velocity
  }
  SUBCASE("symplectic_euler: order 1") {
    const outcome coarse = run<Contact, integrate::symplectic_euler>(100);
    const outcome fine = run<Contact, integrate::symplectic_euler>(200);
    CHECK(std::log2(coarse.velocity_error / fine.velocity_error) == pebble::test::relative(1, 0.1));
  }
}

TEST_CASE("Hertz-Mindlin without its tangential dashpot sticks elastically at any restitution") {
  // At e = 0.5 the normal dashpot is there but idle (the sphere rests); without the tangential
  // one the rocking is the undamped solution, as at e = 1, while EDEM's dashpot damps it.
  const outcome elastic = run<contact::hertz_mindlin, integrate::velocity_verlet>(200);
  const outcome undamped = run<contact::hertz_mindlin, integrate::velocity_verlet>(200, 0.5, false);
  const outcome damped = run<contact::hertz_mindlin, integrate::velocity_verlet>(200, 0.5, true);
  CHECK(undamped.velocity_error == pebble::test::relative(elastic.velocity_error, 1e-6));
  CHECK(undamped.energy_error < 0.01);
  CHECK(damped.velocity_error > 100 * elastic.velocity_error);
}
