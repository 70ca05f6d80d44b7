#pragma once
// Properties every contact x rolling x integrator combination must have, checked on a scene of
// two spheres of different sizes in sliding, spinning contact with each other and with a wall:
// equal and opposite pair forces, angular-momentum balance (except RVD, which by definition
// does not conserve it), no force without overlap, no attraction, and invariance of the loads
// under swapping the particles, rotating the scene and translating it.
#include <doctest/doctest.h>

#include <functional>
#include <support/approx.hpp>
#include <support/policy_product.hpp>
#include <support/scenes.hpp>

namespace pebble::test {

struct two_body_state {
  vec3 xa, xb, va, vb, wa, wb;
};

/// Rigid motion applied to a scene: x -> R x + t on points, R v on vectors.
struct rigid_motion {
  mat3 rotation = mat3::Identity();
  vec3 shift = vec3::Zero();
  vec3 point(const vec3& x) const { return rotation * x + shift; }
  vec3 vector(const vec3& v) const { return rotation * v; }
};

inline two_body_state sliding_pair() {
  const vec3 n = vec3(0.3, -0.5, 0.8).normalized();
  const double ra = 0.005, rb = 0.004, overlap = 2e-5;
  return {vec3(0.01, 0.02, 0.0049), vec3(0.01, 0.02, 0.0049) + (ra + rb - overlap) * n,
          vec3(0.1, -0.05, 0.02),   vec3(-0.1, 0.02, -0.04),
          vec3(3, -2, 1),           vec3(-1, 4, 2)};
}

template <class Cfg>
struct two_body_run {
  glass_and_wall m;
  simulation<Cfg> sim;
  particle_id a{0}, b{1};

  /// Builds the pair (A radius 5 mm, B radius 4 mm) moved by `motion`, A added first unless
  /// `b_first`; with a plane under A when `with_wall`; then runs `steps` steps.
  two_body_run(const two_body_state& s, const rigid_motion& motion, bool b_first, bool with_wall,
               int steps)
      : sim(m.mats, test_law<typename Cfg::contact>()) {
    const auto add_a = [&] {
      return sim.add(shape::sphere{0.005}, m.glass, motion.point(s.xa), motion.vector(s.va),
                     motion.vector(s.wa));
    };
    const auto add_b = [&] {
      return sim.add(shape::sphere{0.004}, m.glass, motion.point(s.xb), motion.vector(s.vb),
                     motion.vector(s.wb));
    };
    if (b_first) {
      b = add_b();
      a = add_a();
    } else {
      a = add_a();
      b = add_b();
    }
    if (with_wall)
      sim.add_wall(wall::plane{motion.point(vec3::Zero()), motion.vector(vec3::UnitZ())}, m.steel);
    sim.gravity(motion.vector(vec3(0, 0, -9.81)));
    sim.time_step(0.02 * sim.rayleigh_time_step());
    for (int k = 0; k < steps; ++k) sim.step();
    sim.update_loads();
  }
};

template <class Cfg>
void check_pair_symmetry() {
  const two_body_state s = sliding_pair();
  two_body_run<Cfg> run(s, {}, false, false, 20);
  const auto& sim = run.sim;
  REQUIRE(sim.force(run.a).norm() > 0);
  // Newton's third law holds exactly: the pair force is added to one body and subtracted from
  // the other.
  CHECK((sim.force(run.a) + sim.force(run.b)).norm() == 0.0);
  const vec3 spin_balance = sim.torque(run.a) + sim.torque(run.b) +
                            sim.position(run.a).cross(sim.force(run.a)) +
                            sim.position(run.b).cross(sim.force(run.b));
  const double torque_scale = sim.torque(run.a).norm() + sim.torque(run.b).norm();
  if constexpr (!rolling::conserves_angular_momentum<typename Cfg::rolling>)
    CHECK(spin_balance.norm() > 1e-6 * torque_scale);  // RVD, EDEM's standard: not balanced
  else
    CHECK(spin_balance.norm() <= 1e-12 * torque_scale);
}

template <class Cfg>
void check_invariance() {
  const two_body_state s = sliding_pair();
  const two_body_run<Cfg> reference(s, {}, false, true, 20);
  const auto& r = reference.sim;
  REQUIRE(r.force(reference.a).norm() > 0);
  REQUIRE(r.torque(reference.a).norm() > 0);
  const double tol = 1e-9;

  SUBCASE("swapping i and j") {
    const two_body_run<Cfg> swapped(s, {}, true, true, 20);
    const auto& w = swapped.sim;
    for (auto [p, q] : {std::pair{reference.a, swapped.a}, std::pair{reference.b, swapped.b}}) {
      CHECK(close(r.force(p), w.force(q), tol));
      CHECK(close(r.torque(p), w.torque(q), tol));
      CHECK(close(r.velocity(p), w.velocity(q), tol));
      CHECK(close(r.angular_velocity(p), w.angular_velocity(q), tol));
    }
  }
  SUBCASE("rotating the scene") {
    rigid_motion m;
    m.rotation = Eigen::AngleAxisd(0.7, vec3(1, 2, -0.5).normalized()).toRotationMatrix();
    const two_body_run<Cfg> turned(s, m, false, true, 20);
    const auto& w = turned.sim;
    for (const particle_id p : {reference.a, reference.b}) {
      CHECK(close(m.vector(r.force(p)), w.force(p), tol));
      CHECK(close(m.vector(r.torque(p)), w.torque(p), tol));
      CHECK(close(m.vector(r.angular_velocity(p)), w.angular_velocity(p), tol));
    }
  }
  SUBCASE("translating the scene") {
    rigid_motion m;
    m.shift = vec3(1.3, -2.7, 0.4);
    const two_body_run<Cfg> moved(s, m, false, true, 20);
    const auto& w = moved.sim;
    // Coordinates near 1 m carry absolute round-off ~1e-16 m into overlaps of ~1e-5 m.
    for (const particle_id p : {reference.a, reference.b}) {
      CHECK(close(r.force(p), w.force(p), 1e-7));
      CHECK(close(r.torque(p), w.torque(p), 1e-7));
    }
  }
}

template <class Cfg>
void check_no_force_without_overlap() {
  glass_and_wall m;
  for (double gap : {0.0, 1e-12, 1e-6}) {
    simulation<Cfg> sim(m.mats, test_law<typename Cfg::contact>());
    sim.add(shape::sphere{0.005}, m.glass, vec3::Zero(), vec3(1, 0.3, 0), vec3(0, 0, 50));
    // 0.005 + 0.004 as the kernel computes it, so that gap = 0 is an overlap of exactly 0.
    sim.add(shape::sphere{0.004}, m.glass, vec3(0.005 + 0.004 + gap, 0, 0), vec3(-1, 0, 0.2),
            vec3(10, 0, 0));
    sim.time_step(1e-7);
    sim.update_loads();
    CHECK(sim.force({0}).norm() == 0.0);
    CHECK(sim.torque({0}).norm() == 0.0);
    CHECK(sim.torque({1}).norm() == 0.0);
  }
}

/// Two spheres barely overlapping and separating fast: damping would pull them together, the
/// clamp forbids it.
template <class Cfg>
void check_no_attraction() {
  glass_and_wall m;
  simulation<Cfg> sim(m.mats, test_law<typename Cfg::contact>());
  sim.add(shape::sphere{0.005}, m.glass, vec3::Zero(), vec3(-2, 0, 0));
  sim.add(shape::sphere{0.005}, m.glass, vec3(0.01 - 1e-9, 0, 0), vec3(2, 0, 0));
  sim.time_step(1e-7);
  sim.update_loads();
  CHECK(sim.force({0}).x() == 0.0);  // would be > 0 (towards B) if the damping attracted
  CHECK(sim.force({1}).x() == 0.0);
}

}  // namespace pebble::test
