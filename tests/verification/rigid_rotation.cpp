// Rotation of rigid clumps against closed forms: the torque-free asymmetric top (Jacobi
// elliptic functions), the precession of a symmetric top, and an elastic, frictionless clump
// bouncing on a plane.
#include <pebble/clumps.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <support/free_top.hpp>
#include <support/top_run.hpp>
#include <vector>

namespace {

using namespace pebble;
using quaternion = Eigen::Quaterniond;

}  // namespace

/// Observed orders from orientation errors after one period at n, 2n, 4n, 8n steps per period.
template <class Rotation>
std::vector<double> observed_orders(double w3, int n) {
  std::vector<double> error, order;
  for (int k = 0; k < 4; ++k)
    error.push_back(test::run_top<Rotation>(1.0, w3, 1, n << k).orientation_error);
  for (std::size_t k = 1; k < error.size(); ++k)
    order.push_back(std::log2(error[k - 1] / error[k]));
  return order;
}

TEST_CASE("torque-free asymmetric top, I = diag(1, 2, 3), against the Jacobi elliptic solution") {
  SUBCASE("splitting: bounded energy error, exact L, unit quaternion, second order") {
    const auto r = test::run_top<integrate::rotation::splitting>(1.0, 1.0, 100, 200);
    CHECK(r.energy_drift < 1e-5);  // measured 4.2e-6
    CHECK(r.momentum_drift < 1e-14);
    CHECK(r.norm_error < 1e-15);
    CHECK(r.orientation_error < 0.05);  // after 100 periods; 0.031 rad measured
    // Bounded, not drifting: the largest error over 100 periods is that of the first 10.
    const auto first = test::run_top<integrate::rotation::splitting>(1.0, 1.0, 10, 200);
    CHECK(r.energy_drift < 1.5 * first.energy_drift);
    for (double p : observed_orders<integrate::rotation::splitting>(1.0, 50))
      CHECK(std::abs(p - 2) < 0.1);
  }
  SUBCASE("near the separatrix (the flip about the intermediate axis)") {
    // w3 = 0.58 puts M^2 within 1 % of 2 E I2: k = 0.99, the period is 2.7 times the first case.
    // The orientation is sensitive there: 1600 steps per period keep 10 periods within 0.05 rad.
    const auto r = test::run_top<integrate::rotation::splitting>(1.0, 0.58, 10, 1600);
    CHECK(r.energy_drift < 1e-5);
    CHECK(r.orientation_error < 0.05);
    for (double p : observed_orders<integrate::rotation::splitting>(0.58, 200))
      CHECK(std::abs(p - 2) < 0.1);
  }
  SUBCASE("Favier's direction cosines and the explicit quaternion: first order, energy not kept") {
    const auto d = test::run_top<integrate::rotation::direction_cosines>(1.0, 1.0, 100, 200);
    const auto x = test::run_top<integrate::rotation::explicit_quaternion>(1.0, 1.0, 100, 200);
    CHECK(d.energy_drift > 0.01);  // measured 0.13
    CHECK(x.energy_drift > 0.1);   // measured 1.5: it drifts to the top's most energetic state
    CHECK(d.norm_error < 1e-15);   // both renormalise
    // Their errors reach the asymptotic regime only from a few hundred steps per period.
    for (double p : observed_orders<integrate::rotation::direction_cosines>(1.0, 400))
      CHECK(std::abs(p - 1) < 0.1);
    for (double p : observed_orders<integrate::rotation::explicit_quaternion>(1.0, 400))
      CHECK(std::abs(p - 1) < 0.15);
  }
}

namespace {

/// A free symmetric top: a rod of three elements, L at an angle to its axis. Returns the angle
/// between the simulated axis and the exact one, a0 turned about L by |L| t / I_t, after `turns`
/// precession periods at `steps_per_turn`.
template <class Rotation>
double precession_error(double turns, int steps_per_turn) {
  materials mats;
  const auto m = mats.add({.density = 1000, .young_modulus = 1e7, .poisson_ratio = 0.3});
  mats.pair(m, m, {.restitution = 1});
  simulation<test::shaped<shape::axisymmetric_clump, Rotation>> sim(mats);
  const shape::axisymmetric_clump rod("rod", {{0, 0.004}, {0.006, 0.005}, {0.012, 0.004}});
  const vec3 a0 = vec3(0.2, 0.1, 1).normalized();
  sim.add(rod, m, vec3::Zero(), a0, vec3::Zero(), vec3(3, -1, 7));
  sim.on_warning([](const std::string&) {});
  const vec3 l = sim.angular_momentum({0});
  const double transverse = 1000 * rod.transverse_inertia(), rate = l.norm() / transverse;
  const double period = 2 * M_PI / rate;
  sim.time_step(period / steps_per_turn);
  for (long k = 0; k < std::lround(turns * steps_per_turn); ++k) sim.step();
  const vec3 exact = Eigen::AngleAxisd(rate * sim.time(), l.normalized()) * a0;
  return std::atan2(sim.orientation({0}).cross(exact).norm(), sim.orientation({0}).dot(exact));
}

}  // namespace

TEST_CASE("symmetric top: the axis precesses about L at |L| / I_t") {
  // The axial splitting is the exact flow: any step, round-off error only.
  CHECK(precession_error<integrate::rotation::splitting>(50, 7) < 1e-10);
  CHECK(precession_error<integrate::rotation::splitting>(50, 200) < 1e-10);
  // Favier's direction-cosine update: first order.
  const double coarse = precession_error<integrate::rotation::direction_cosines>(5, 200);
  const double fine = precession_error<integrate::rotation::direction_cosines>(5, 400);
  CHECK(coarse > 1e-4);
  CHECK(coarse / fine == pebble::test::relative(2, 0.1));
}

namespace {

/// A free general clump with supplied symmetric moments (I_t, I_t, I_s): the exact orientation
/// is q(t) = R_L(|L| t / I_t) q0 R_e((1/I_s - 1/I_t) L_e t), e the body's symmetry axis, L_e
/// the component of L along it. Returns the angle between simulated and exact orientation after
/// `turns` precession periods at `steps_per_turn`.
double symmetric_clump_error(double transverse, double axial, double turns, int steps_per_turn) {
  materials mats;
  const auto m = mats.add({.density = 1, .young_modulus = 1e7, .poisson_ratio = 0.3});
  mats.pair(m, m, {.restitution = 1});
  simulation<test::shaped<shape::clump, integrate::rotation::splitting>> sim(mats);
  const shape::clump top(
      "top", {{vec3::Zero(), 0.1}},
      shape::mass_properties{1, vec3::Zero(), vec3(transverse, transverse, axial).asDiagonal()});
  const quaternion q0(Eigen::AngleAxisd(0.6, vec3(1, -2, 0.5).normalized()));
  sim.add(top, m, vec3::Zero(), q0, vec3::Zero(), vec3(3, -1, 7));
  sim.on_warning([](const std::string&) {});
  // The principal moments ascend: the symmetry axis is the body's first axis for a prolate top.
  const vec3 e = axial < transverse ? vec3::UnitX() : vec3::UnitZ();
  const vec3 l = sim.angular_momentum({0});
  const double precession = l.norm() / transverse;
  const double spin = (1 / axial - 1 / transverse) * l.dot(q0 * e);
  sim.time_step(2 * M_PI / precession / steps_per_turn);
  for (long k = 0; k < std::lround(turns * steps_per_turn); ++k) sim.step();
  const double t = sim.time();
  const quaternion exact = quaternion(Eigen::AngleAxisd(precession * t, l.normalized())) * q0 *
                           quaternion(Eigen::AngleAxisd(spin * t, e));
  return sim.orientation({0}).angularDistance(exact);
}

}  // namespace

TEST_CASE("symmetric general clump: the splitting turns it exactly") {
  // Oblate and prolate tops; 7 and 200 steps per turn exceed the tangent's series range, 2000
  // stay inside it.
  for (const double axial : {1.8, 0.4})
    for (const int steps : {7, 200, 2000}) {
      CAPTURE(axial);
      CAPTURE(steps);
      CHECK(symmetric_clump_error(1.0, axial, 20, steps) < 1e-10);
    }
}

namespace {

/// Largest relative error of the mechanical energy (kinetic, gravitational, normal springs) of a
/// spinning tri-sphere clump bouncing elastically, without friction, on a rigid plane for 0.5 s,
/// at time step fraction f of the Rayleigh time.
double bounce_energy_error(double f) {
  materials mats;
  const auto glass = mats.add({.density = 2500, .young_modulus = 5e8, .poisson_ratio = 0.3});
  const auto rigid = mats.add_rigid();
  mats.pair(glass, glass, {.restitution = 1});
  mats.pair(glass, rigid, {.restitution = 1, .friction = 0});
  simulation<test::shaped<shape::clump>> sim(mats);
  const shape::clump tri(
      "tri", {{{0, 0, 0}, 0.004}, {{0.005, 0, 0}, 0.004}, {{0.0025, 0.0043, 0}, 0.004}});
  sim.add(tri, glass, {0, 0, 0.03},
          quaternion(Eigen::AngleAxisd(0.7, vec3(1, 2, 0.5).normalized())), vec3(0.1, 0, 0),
          vec3(20, -35, 10));
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, rigid);
  sim.gravity({0, 0, -9.81});
  sim.time_step(f * sim.rayleigh_time_step());
  const auto energy = [&] {
    const observables o = observe(sim);
    return o.kinetic_translational + o.kinetic_rotational +
           sim.mass({0}) * 9.81 * sim.position({0}).z() + sim.contact_elastic_energy().first;
  };
  sim.update_loads();
  const double e0 = energy();
  double contact_time = 0, worst = 0;
  while (sim.time() < 0.5) {
    sim.step();
    contact_time += observe(sim).wall_contacts > 0 ? sim.time_step() : 0;
    worst = std::max(worst, std::abs(energy() - e0) / e0);
  }
  REQUIRE(contact_time > 4e-4);  // several bounces, on one or more elements each
  return worst;
}

}  // namespace

TEST_CASE("an elastic, frictionless clump bouncing on a plane keeps its energy") {
  // The error is the integrators' (contact and rotation), not a leak: it falls at second order.
  const double coarse = bounce_energy_error(0.1), fine = bounce_energy_error(0.05);
  CHECK(coarse < 2e-3);  // measured 8e-4
  CHECK(fine < coarse / 3);
}
