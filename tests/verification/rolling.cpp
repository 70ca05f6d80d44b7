// Rolling resistance on a plane against the rigid-body solutions of a sphere rolling without
// slip (PHYSICS.md): with a torque M opposing the rolling, (m + I/R^2) dv/dt = -M/R.
//  constant torque, M = mu_r R m g: deceleration 5/7 mu_r g, stop after 7 v0^2/(10 mu_r g)
//    in 7 v0/(5 mu_r g); on an incline it holds while tan(theta) <= mu_r.
//  RVD on a wall contact is the same torque, and so is EDEM's standard rolling friction (the
//    sphere's own spin is its rolling); a rolling friction given as a length eta is mu_r = eta/R.
//  EDEM's standard model resists each body's own spin, RVD the sum of the spins: two spheres
//    turning against each other are braked by the first and not by the second.
//  viscous, M = mu_r m g R^2 w: v = v0 exp(-5/7 mu_r g t).
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <tuple>

namespace {

using namespace pebble;

constexpr double g = 9.81, r = 0.005, density = 2500;

struct rolling_scene {
  materials mats;
  material_id glass, floor;
  /// mu_r as a coefficient, or as the length mu_r r of the sphere's radius.
  explicit rolling_scene(double rolling_friction, bool as_length = false) {
    glass = mats.add({.density = density, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
    floor = mats.add({.density = 7800, .young_modulus = 2.1e11, .poisson_ratio = 0.3});
    const pair_parameters p =
        as_length ? pair_parameters{.restitution = 0.5,
                                    .friction = 0.5,
                                    .rolling_friction_length = rolling_friction * r}
                  : pair_parameters{
                        .restitution = 0.5, .friction = 0.5, .rolling_friction = rolling_friction};
    mats.pair(glass, glass, p);
    mats.pair(glass, floor, p);
  }
};

/// A sphere resting at its Hertz equilibrium overlap on a plane through the origin with unit
/// normal n (gravity along -z), rolling without slip at speed v0 down the slope direction.
template <class Rolling>
simulation<test::bundle<contact::hertz_mindlin, Rolling>> rolling_sphere(const rolling_scene& s,
                                                                         const vec3& n, double v0,
                                                                         Rolling model = {}) {
  simulation<test::bundle<contact::hertz_mindlin, Rolling>> sim(s.mats, {}, model);
  const auto& m = s.mats[s.glass];
  const double e_star = 1 / ((1 - 0.09) / m.young_modulus + (1 - 0.09) / 2.1e11);
  const double mass = density * 4.0 / 3.0 * M_PI * r * r * r;
  const double overlap = std::pow(3 * mass * g * n.z() / (4 * e_star * std::sqrt(r)), 2.0 / 3.0);
  const vec3 downhill = n.z() < 1 ? vec3(-n.x(), 0, 0).normalized() : vec3::UnitX();
  const vec3 along = (downhill - downhill.dot(n) * n).normalized();
  // No slip at the contact point, whose lever arm is r - overlap/2.
  sim.add(shape::sphere{r}, s.glass, (r - overlap) * n, v0 * along,
          v0 / (r - overlap / 2) * n.cross(along));
  sim.add_wall(wall::plane{vec3::Zero(), n}, s.floor);
  sim.gravity({0, 0, -g});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  return sim;
}

template <class Rolling>
void check_stopping(double mu_r, bool as_length = false) {
  const double v0 = 0.3;
  const rolling_scene s(mu_r, as_length);
  auto sim = rolling_sphere<Rolling>(s, vec3::UnitZ(), v0);
  const double x0 = sim.position({0}).x();
  double stop_time = -1;
  while (sim.time() < 3 * 7 * v0 / (5 * mu_r * g)) {
    sim.step();
    if (sim.velocity({0}).x() <= 1e-4 * v0) {
      stop_time = sim.time();
      break;
    }
  }
  REQUIRE(stop_time > 0);
  CHECK(sim.position({0}).x() - x0 == pebble::test::relative(7 * v0 * v0 / (10 * mu_r * g), 0.01));
  CHECK(stop_time == pebble::test::relative(7 * v0 / (5 * mu_r * g), 0.01));
}

}  // namespace

TEST_CASE("constant torque: a rolling sphere stops after 7 v0^2 / (10 mu_r g)") {
  check_stopping<rolling::constant_torque>(0.05);
}

TEST_CASE("RVD on a wall contact: the same stopping distance as the constant torque") {
  check_stopping<rolling::rvd>(0.05);
}

TEST_CASE("EDEM's standard rolling friction on a plane: the constant torque's stopping distance") {
  check_stopping<rolling::edem_standard>(0.05);
}

TEST_CASE("a rolling friction given as a length eta acts as mu_r = eta / R") {
  check_stopping<rolling::constant_torque>(0.05, true);
  check_stopping<rolling::rvd>(0.05, true);
  check_stopping<rolling::edem_standard>(0.05, true);
}

TEST_CASE("EDEM's standard model brakes each body's own spin; RVD the sum of the spins") {
  // Two spheres touching along x, turning about y against each other at 3 and -3 rad/s: their
  // surfaces roll over each other at the contact without relative rolling of the pair's sum.
  rolling::geometry g{};
  g.normal = vec3::UnitX();
  g.angular_velocity_i = vec3(0, 3, 0);
  g.angular_velocity_j = vec3(0, -3, 0);
  g.normal_force = 2;
  g.effective_radius = 0.5e-3;
  g.arm_length_i = 1e-3;
  g.arm_length_j = 2e-3;
  g.time_step = 1e-6;
  const rolling::friction_coefficients c{0.1, 0};
  rolling::no_history h;
  const rolling::torque edem = rolling::edem_standard{}.evaluate(g, c, h);
  CHECK((edem.on_i - vec3(0, -0.1 * 1e-3 * 2, 0)).norm() < 1e-15);
  CHECK((edem.on_j - vec3(0, 0.1 * 2e-3 * 2, 0)).norm() < 1e-15);
  const rolling::torque sum = rolling::rvd{}.evaluate(g, c, h);
  CHECK(sum.on_i == vec3::Zero());
  // A length replaces mu_r R: the same torque for either arm.
  const rolling::torque length = rolling::edem_standard{}.evaluate(g, {0, 1e-4}, h);
  CHECK(length.on_i.norm() == doctest::Approx(2e-4));
  CHECK(length.on_j.norm() == doctest::Approx(2e-4));
  // At a wall (arm_length_j = 0) the wall receives nothing.
  g.arm_length_j = 0;
  CHECK(rolling::edem_standard{}.evaluate(g, c, h).on_j == vec3::Zero());
}

TEST_CASE("rolling friction as a length is refused where it has no meaning") {
  materials mats;
  const auto a = mats.add({.density = density, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  std::string message;
  try {
    mats.pair(a, a, {.restitution = 0.5, .rolling_friction = 0.1, .rolling_friction_length = 1e-4});
  } catch (const invalid_parameter& e) {
    message = e.what();
  }
  CHECK(message.find("are both set; give the rolling friction either as a coefficient or as a "
                     "length") != std::string::npos);
  mats.pair(a, a, {.restitution = 0.5, .rolling_friction_length = 1e-4});
  message.clear();
  try {
    simulation<test::bundle<contact::hertz_mindlin, rolling::viscous>> sim(mats);
  } catch (const invalid_parameter& e) {
    message = e.what();
  }
  CHECK(message.find("rolling::viscous: rolling_friction_length = 0.0001 m") != std::string::npos);
}

TEST_CASE("viscous rolling: the speed decays as exp(-5/7 mu_r g t)") {
  const double mu_r = 0.2, v0 = 0.3;  // mu_r in s/m
  const rolling_scene s(mu_r);
  auto sim = rolling_sphere<rolling::viscous>(s, vec3::UnitZ(), v0);
  for (double t : {0.25, 0.5, 1.0}) {
    while (sim.time() < t) sim.step();
    CAPTURE(t);
    CHECK(sim.velocity({0}).x() ==
          pebble::test::relative(v0 * std::exp(-5.0 / 7.0 * mu_r * g * sim.time()), 0.01));
  }
}

TEST_CASE(
    "constant torque on an incline: holds while tan(theta) <= mu_r, else rolls at 5/7 g (sin - "
    "mu_r cos)") {
  const double mu_r = 0.1;
  const rolling_scene s(mu_r);
  // Average speed over [0.1 s, 0.3 s], after the contact has settled, at time step fraction f
  // of the Rayleigh time; and the distance covered in that window.
  const auto speed_on_slope = [&](double theta, double f) {
    const vec3 n(-std::sin(theta), 0, std::cos(theta));
    auto sim = rolling_sphere<rolling::constant_torque>(s, n, 0.0);
    sim.time_step(f * sim.rayleigh_time_step());
    while (sim.time() < 0.1) sim.step();
    const vec3 x0 = sim.position({0});
    const double t0 = sim.time();
    while (sim.time() < 0.3) sim.step();
    return std::tuple{(sim.position({0}) - x0).norm() / (sim.time() - t0), sim, t0};
  };
  for (double ratio : {0.5, 0.9}) {
    CAPTURE(ratio);
    const double theta = std::atan(ratio * mu_r);
    // Held: near rest the bounded torque acts like a viscous torque of coefficient I/(2 dt), so
    // the sphere creeps at about 2 r alpha dt, alpha = 5/2 g sin(theta)/r the angular
    // acceleration friction would give it. The creep is numerical: it halves with dt.
    const auto [creep, sim, t0] = speed_on_slope(theta, 0.2);
    const auto [finer_creep, finer, t1] = speed_on_slope(theta, 0.1);
    const double bound = 2 * 2.5 * g * std::sin(theta) * sim.time_step();
    CHECK(creep < 1.5 * bound);
    CHECK(finer_creep / creep == pebble::test::relative(0.5, 0.1));
  }
  {
    // Rolls: constant acceleration a, s(t) = a t^2 / 2 from rest (the settling takes < 1 ms).
    const double theta = std::atan(2 * mu_r);
    const auto [speed, sim, t0] = speed_on_slope(theta, 0.2);
    const double a = 5.0 / 7.0 * g * (std::sin(theta) - mu_r * std::cos(theta));
    CHECK(speed == pebble::test::relative(0.5 * a * (sim.time() + t0), 0.01));
  }
}

namespace {

/// Near rest, a sphere on a plane (where RVD's spin is the sphere's own) spun slightly: the
/// bounded torque settles it, the plain one keeps it chattering.
template <class Rolling>
void check_settling_near_rest() {
  const double mu_r = 0.05;
  const rolling_scene s(mu_r);
  const double mass = density * 4.0 / 3.0 * M_PI * r * r * r, inertia = 0.4 * mass * r * r;
  for (bool bounded : {true, false}) {
    CAPTURE(bounded);
    auto sim = rolling_sphere<Rolling>(s, vec3::UnitZ(), 1e-4, {.bounded = bounded});
    while (sim.time() < 0.05) sim.step();
    double largest_spin = 0;
    for (int k = 0; k < 200; ++k) {
      sim.step();
      largest_spin = std::max(largest_spin, sim.angular_velocity({0}).norm());
    }
    // One step of the full torque changes the spin by about mu_r r m g dt / I (the rolling
    // inertia about the contact point is 7/5 I, which only lowers it).
    const double one_step = mu_r * r * mass * g * sim.time_step() / inertia;
    if (bounded)
      CHECK(largest_spin < 1e-3 * one_step);
    else
      CHECK(largest_spin > 0.1 * one_step);
  }
}

}  // namespace

TEST_CASE("constant torque near rest: the bounded form settles, the plain form chatters") {
  check_settling_near_rest<rolling::constant_torque>();
}

TEST_CASE("RVD near rest: the bounded form settles, the plain form chatters") {
  check_settling_near_rest<rolling::rvd>();
}

TEST_CASE("RVD between two spheres: the bound is half the torque that stops w_i + w_j in a step") {
  // Both bodies receive tau, so w_i + w_j changes by tau (1/I_i + 1/I_j) dt per step.
  rolling::geometry g{};
  g.normal = vec3::UnitX();
  g.angular_velocity_i = vec3(0, 2e-3, 0);
  g.angular_velocity_j = vec3(0, 1e-3, 0);
  g.normal_force = 2;
  g.effective_radius = 0.5e-3;
  g.shared_inverse_inertia = 4e8;
  g.time_step = 1e-6;
  const rolling::friction_coefficients c{0.1, 0};
  rolling::no_history h;
  // The plain torque, mu_r R* F_n = 1e-4 N m, would change the spin by 4e-2 rad/s in one step,
  // far more than its 3e-3 rad/s: the bound, 3e-3 / (2 dt 4e8) = 3.75e-6 N m, applies.
  const rolling::torque plain = rolling::rvd{.bounded = false}.evaluate(g, c, h);
  CHECK(plain.on_i.y() == doctest::Approx(-1e-4).epsilon(1e-12));
  const rolling::torque held = rolling::rvd{}.evaluate(g, c, h);
  CHECK(held.on_i.y() == doctest::Approx(-3.75e-6).epsilon(1e-12));
  CHECK(held.on_j.y() == held.on_i.y());
  // Fast enough, the bounded torque is the plain one.
  g.angular_velocity_i = vec3(0, 1, 0);
  CHECK(rolling::rvd{}.evaluate(g, c, h).on_i.y() == doctest::Approx(-1e-4).epsilon(1e-12));
}

namespace {

/// A sphere squeezed between four planes at x = +-a and y = +-a, without gravity or sliding
/// friction (whose spring would hold the spin too), spun slightly about z, which lies across all
/// four normals: each contact's torque brakes the same spin. Returns the largest spin over 200
/// steps after 200 steps.
template <class Rolling>
double largest_spin_between_four_walls(rolling_scene& s, double a) {
  s.mats.pair(s.glass, s.floor, {.restitution = 0.5, .friction = 0, .rolling_friction = 0.05});
  simulation<test::bundle<contact::hertz_mindlin, Rolling>> sim(s.mats);
  for (const vec3& n : {vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0)})
    sim.add_wall(wall::plane{-a * n, n}, s.floor);
  sim.add(shape::sphere{r}, s.glass, vec3::Zero(), vec3::Zero(), vec3(0, 0, 1e-4));
  sim.time_step(0.2 * sim.rayleigh_time_step());
  for (int k = 0; k < 200; ++k) sim.step();
  double largest = 0;
  for (int k = 0; k < 200; ++k) {
    sim.step();
    largest = std::max(largest, sim.angular_velocity({0}).norm());
  }
  return largest;
}

}  // namespace

TEST_CASE("bounded rolling with four contacts braking one spin: the shared bound settles it") {
  // Each contact's own bound, half the torque that stops the spin in a step, would sum to twice
  // the stopping torque over four contacts, beyond the stability limit: the spin would keep
  // reversing (it does, when every body's count is taken as 1). Shared by the four (z = 4), the
  // bound lets their sum stop it.
  const double mu_r = 0.05, overlap = 1e-4 * r;
  rolling_scene s(mu_r);
  const double mass = density * 4.0 / 3.0 * M_PI * r * r * r, inertia = 0.4 * mass * r * r;
  // The Hertz force F = 4/3 E* sqrt(r) delta^1.5, and the change of the spin in one step of
  // one plain torque, mu_r r F dt / I.
  const auto& m = s.mats[s.glass];
  const double e_star = 1 / ((1 - 0.09) / m.young_modulus + (1 - 0.09) / 2.1e11);
  const double force = 4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(overlap, 1.5);
  simulation<test::bundle<contact::hertz_mindlin, rolling::rvd>> probe(s.mats);
  probe.add(shape::sphere{r}, s.glass, vec3::Zero());
  const double one_step = mu_r * r * force * 0.2 * probe.rayleigh_time_step() / inertia;
  CHECK(largest_spin_between_four_walls<rolling::rvd>(s, r - overlap) < 1e-3 * one_step);
  CHECK(largest_spin_between_four_walls<rolling::constant_torque>(s, r - overlap) <
        1e-3 * one_step);
}

namespace {

// Stand-ins for the bodies, the pair list and a wall set with an analytic wall and a mesh, as
// rolling_shares::count reads them.
struct two_element_bodies {  // bodies 0 and 1 of two elements each, body 2 of one
  std::size_t size() const { return 3; }
  std::uint32_t body_of(std::uint32_t e) const { return e / 2; }
  double rolling_inverse_inertia(std::uint32_t b) const { return 10.0 * (b + 1); }
};
struct pair_rows {  // element 0 - elements 2, 3, 4; element 2 - element 4
  std::vector<std::uint32_t> begin{0, 3, 3, 4, 4, 4}, neighbors{2, 3, 4, 4};
  std::size_t rows() const { return begin.size() - 1; }
  std::uint32_t row_begin(std::uint32_t i) const { return begin[i]; }
  std::uint32_t row_end(std::uint32_t i) const { return begin[i + 1]; }
  std::uint32_t neighbor(std::uint32_t slot) const { return neighbors[slot]; }
};
struct plane_candidates {
  std::vector<std::uint32_t> elements;
  std::size_t size() const { return elements.size(); }
  std::uint32_t element(std::size_t k) const { return elements[k]; }
};
struct mesh_candidates : plane_candidates {
  static constexpr std::size_t slot_count = 4;
  std::vector<std::uint32_t> starts;  // each candidate's triangles [starts[k], starts[k + 1])
  index_range triangles(std::size_t k) const { return {starts[k], starts[k + 1]}; }
};
template <class Candidates>
struct candidate_set {
  std::vector<Candidates> candidates;
};
struct two_sets {
  candidate_set<plane_candidates> planes{{{{1, 4}}, {{4}}}};
  candidate_set<mesh_candidates> meshes{{mesh_candidates{{{3}}, {0, 6}}}};
  template <class F>
  void for_each_set(F&& f) const {
    f(planes);
    f(meshes);
  }
};

}  // namespace

TEST_CASE("rolling shares: each body's contact candidates over its moment of inertia") {
  detail::rolling_shares shares;
  shares.count(two_element_bodies{}, pair_rows{}, two_sets{});
  // Body 0: three pairs from element 0, and element 1 on a plane. Body 1: its elements 2 and 3
  // are in three pairs, and element 3 near a mesh, with six triangles but at most four slots.
  // Body 2: two pairs and two planes.
  CHECK(shares[0] == 4 * 10.0);
  CHECK(shares[1] == 7 * 20.0);
  CHECK(shares[2] == 4 * 30.0);
}
