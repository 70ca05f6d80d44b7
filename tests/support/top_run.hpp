#pragma once
// The torque-free asymmetric top run by the library and measured against its closed form
// (support/free_top.hpp): used by the rotation verification and the accuracy benchmark.
#include <pebble/clumps.hpp>

#include <chrono>
#include <cmath>
#include <support/bundle.hpp>
#include <support/free_top.hpp>

namespace pebble::test {

struct top_run {
  double energy_drift = 0;       ///< max |E - E0| / E0
  double momentum_drift = 0;     ///< max |L - L0| / |L0|
  double norm_error = 0;         ///< max ||q| - 1|
  double orientation_error = 0;  ///< angle between the final orientation and the exact one [rad]
  double seconds = 0;            ///< wall time of the steps and their energy readings [s]
};

/// A single clump with principal moments diag(1, 2, 3) (supplied), no contacts, no gravity,
/// run for `periods` periods of the body angular velocity at `steps_per_period`.
template <class Rotation>
top_run run_top(double w1, double w3, double periods, int steps_per_period) {
  const vec3 moments(1, 2, 3);
  const test::free_top exact(moments, w1, w3);
  materials mats;
  const auto m = mats.add({.density = 1, .young_modulus = 1e7, .poisson_ratio = 0.3});
  mats.pair(m, m, {.restitution = 1});
  simulation<test::shaped<shape::clump, Rotation>> sim(mats);
  const shape::clump top("top", {{vec3::Zero(), 0.1}},
                         shape::mass_properties{1, vec3::Zero(), moments.asDiagonal()});
  const Eigen::Quaterniond q0 = exact.orientation(0);
  sim.add(top, m, vec3::Zero(), q0, vec3::Zero(), q0 * exact.body_angular_velocity(0));
  const double period = exact.period();
  const long steps = std::lround(periods * steps_per_period);
  sim.time_step(period / steps_per_period);
  sim.on_warning([](const std::string&) {});
  const vec3 l0 = sim.angular_momentum({0});
  top_run r;
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    sim.step();
    const double e = observe(sim).kinetic_rotational;
    r.energy_drift = std::max(r.energy_drift, std::abs(e - exact.energy()) / exact.energy());
    r.momentum_drift =
        std::max(r.momentum_drift, (sim.angular_momentum({0}) - l0).norm() / l0.norm());
    r.norm_error = std::max(r.norm_error, std::abs(sim.orientation({0}).norm() - 1));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.orientation_error = sim.orientation({0}).angularDistance(exact.orientation(sim.time()));
  return r;
}

}  // namespace pebble::test
