// Stability of every contact law x integrator on the elastic crystal (stress/crystal.hpp):
// the largest stable step found by bisection, compared with the Rayleigh estimate; the failure
// mode beyond it (an error naming the step and particle, never NaN); and the energy drift of a
// long run at the recommended step. The asserted bounds are the measured ones with a margin,
// so that a change which makes stability worse fails here.
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <stress/crystal.hpp>
#include <support/errors.hpp>

namespace {

using namespace pebble;

template <class Config>
struct elastic_crystal {
  material_id glass{};
  simulation<Config> sim;
  explicit elastic_crystal(const test::crystal_spec& spec = {})
      : sim(test::elastic_glass(glass), test::law_for<typename Config::contact>(spec.speed)) {
    test::fill_crystal(sim, glass, spec);
    sim.on_warning([](const std::string&) {});  // steps beyond 0.3 T_R are the point here
  }
};

/// Runs `contact_times` Hertz contact durations at dt = fraction T_R and tells whether the
/// energy stayed below twice its start (a run that the library stops counts as unstable).
template <class Config>
bool stays_bounded(double fraction, double contact_times = 50) {
  elastic_crystal<Config> c;
  c.sim.time_step(fraction * c.sim.rayleigh_time_step());
  c.sim.update_loads();
  const double start = test::total_energy(c.sim);
  const double end = contact_times * c.sim.hertz_contact_time(test::crystal_spec{}.speed);
  try {
    while (c.sim.time() < end) {
      for (int k = 0; k < 10; ++k) c.sim.step();
      if (!(test::total_energy(c.sim) < 2 * start)) return false;
    }
  } catch (const simulation_error&) {
    return false;
  }
  return true;
}

/// Bisection on the fraction of the Rayleigh time, to 1 %.
template <class Config>
double largest_stable_fraction() {
  double stable = 0.05, unstable = 0.1;
  REQUIRE(stays_bounded<Config>(stable));
  while (stays_bounded<Config>(unstable)) {
    stable = unstable;
    unstable *= 2;
    REQUIRE(unstable < 100);
  }
  while (unstable - stable > 0.01 * stable) {
    const double middle = 0.5 * (stable + unstable);
    (stays_bounded<Config>(middle) ? stable : unstable) = middle;
  }
  return stable;
}

/// Largest relative deviation of the total energy from its start over `steps` at 0.2 T_R.
template <class Config>
double energy_deviation(long steps) {
  elastic_crystal<Config> c;
  c.sim.time_step(0.2 * c.sim.rayleigh_time_step());
  c.sim.update_loads();
  const double start = test::total_energy(c.sim);
  double worst = 0;
  for (long n = 0; n < steps; n += 100) {
    for (int k = 0; k < 100; ++k) c.sim.step();
    worst = std::max(worst, std::abs(test::total_energy(c.sim) - start) / start);
  }
  return worst;
}

// The figures per combination as measured: the largest stable step in Rayleigh times (asserted
// with a 10 % margin), and the largest energy deviation over 2e4 and 1e6 steps at 0.2 T_R
// (asserted as bounds 1.5 times the measured value). docs/stability.md explains them: the
// elastic crystal gains energy at a rate of order dt^2 from contacts that open and close
// between steps, less under Hertz, whose force starts with zero slope, than under Hookean.
struct figures {
  double stable_fraction, deviation_short, deviation_long;
};

template <class Contact, class Integrator, figures Bounds>
struct pair_of {
  using contact = Contact;
  using integrator = Integrator;
  using config = test::bundle<Contact, rolling::none, Integrator>;
  static constexpr figures bounds = Bounds;
};

using combinations = std::tuple<
    pair_of<contact::hookean, integrate::velocity_verlet, figures{1.35, 0.016, 0.16}>,
    pair_of<contact::hookean, integrate::symplectic_euler, figures{1.32, 0.021, 0.17}>,
    pair_of<contact::hertz_mindlin, integrate::velocity_verlet, figures{1.24, 0.0085, 0.03}>,
    pair_of<contact::hertz_mindlin, integrate::symplectic_euler, figures{1.21, 0.026, 0.06}>>;

}  // namespace

TEST_CASE_TEMPLATE_DEFINE("largest stable step, and the failure beyond it", P, stable_step) {
  using config = typename P::config;
  const double limit = largest_stable_fraction<config>();
  MESSAGE(P::contact::name, " + ", P::integrator::name, ": largest stable step ", limit, " T_R");
  // The recommended 0.2 T_R is safe with room to spare, and the limit has not fallen.
  CHECK(limit > 0.2);
  CHECK(limit >= 0.9 * P::bounds.stable_fraction);

  // Twice beyond the limit the run stops with an error naming the step and the particle.
  elastic_crystal<config> c;
  c.sim.time_step(2 * limit * c.sim.rayleigh_time_step());
  const std::string message = test::message_of<simulation_error>([&] {
    for (long n = 0; n < 1000000; ++n) c.sim.step();
  });
  MESSAGE(message);
  CHECK(test::contains(message, "at step "));
  CHECK(test::contains(message, "particle #"));
}
TEST_CASE_TEMPLATE_APPLY(stable_step, combinations);

/// Runs the crystal for `steps` at 0.2 T_R and checks the largest energy deviation against bound.
template <class P>
void check_energy_deviation(long steps, double bound) {
  const double deviation = energy_deviation<typename P::config>(steps);
  MESSAGE(P::contact::name, " + ", P::integrator::name, ": largest energy deviation ", deviation,
          " over ", steps, " steps");
  CHECK(deviation < bound);
}

TEST_CASE_TEMPLATE_DEFINE("energy of the elastic crystal stays bounded at 0.2 T_R", P, drift) {
  check_energy_deviation<P>(20000, P::bounds.deviation_short);
}
TEST_CASE_TEMPLATE_APPLY(drift, combinations);

TEST_SUITE("long") {
  TEST_CASE_TEMPLATE_DEFINE("energy of the elastic crystal over a million steps", P, long_drift) {
    check_energy_deviation<P>(1000000, P::bounds.deviation_long);
  }
  TEST_CASE_TEMPLATE_APPLY(long_drift, combinations);
}
