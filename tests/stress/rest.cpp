// Long contact at rest: clumps of 20 elements whose elements all touch at once, and a dense bed
// of spheres at rest under every rolling model, which must not creep or gain energy from
// friction or rolling resistance. The fast variants run in the normal suite; the doctest suite
// "long" holds the bed ten times longer.
#include <pebble/clumps.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <stress/crystal.hpp>
#include <support/approx.hpp>
#include <support/bundle.hpp>

namespace {

using namespace pebble;

constexpr double radius = 0.005, g = 9.81;

/// A rod of n element spheres of 5 mm spaced 5 mm along its axis, laid along world x.
template <class Shape>
Shape rod(int n) {
  const auto offset = [&](int k) { return (k - 0.5 * (n - 1)) * radius; };
  if constexpr (std::is_same_v<Shape, shape::axisymmetric_clump>) {
    std::vector<shape::axial_element> e;
    for (int k = 0; k < n; ++k) e.push_back({offset(k), radius});
    return Shape("rod", e);
  } else {
    std::vector<shape::element> e;
    for (int k = 0; k < n; ++k) e.push_back({vec3(offset(k), 0, 0), radius});
    return Shape("rod", e);
  }
}

template <class Simulation, class Shape>
void add_along_x(Simulation& sim, const Shape& s, material_id m, const vec3& x) {
  if constexpr (std::is_same_v<Shape, shape::axisymmetric_clump>)
    sim.add(s, m, x, vec3(1, 0, 0));
  else  // the principal frame orders inertia ascending: body x is the rod's axis
    sim.add(s, m, x, Eigen::Quaterniond::Identity());
}

/// Two 20-element rods side by side on the floor between two side walls, each pressed 20 um
/// (or nothing) into the floor, the other rod and its side wall: 20 element pairs and 80
/// element-wall contacts at once.
template <class Shape, class Config = test::shaped<Shape>>
simulation<Config> rods_side_by_side(double restitution, double friction, bool squeezed = true) {
  material_id glass{};
  simulation<Config> sim(
      test::glass_with({.restitution = restitution, .friction = friction}, glass));
  const Shape r = rod<Shape>(20);
  const double squeeze = squeezed ? 2e-5 : 0.0;
  add_along_x(sim, r, glass, {0, 0, radius - squeeze});
  add_along_x(sim, r, glass, {0, 2 * radius - squeeze, radius - squeeze});
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, glass);
  sim.add_wall(wall::plane{{0, -radius + squeeze, 0}, {0, 1, 0}}, glass);
  sim.add_wall(wall::plane{{0, 3 * radius - 2 * squeeze, 0}, {0, -1, 0}}, glass);
  sim.gravity({0, 0, -g});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.update_loads();
  return sim;
}

/// Kinetic + contact-spring + gravitational energy [J].
template <class Simulation>
double mechanical_energy(const Simulation& sim) {
  double potential = 0;
  for (std::uint32_t b = 0; b < sim.size(); ++b)
    potential += sim.mass({b}) * g * sim.position({b}).z();
  return test::total_energy(sim) + potential;
}

}  // namespace

TEST_CASE_TEMPLATE("clumps with all 20 elements in contact at once", Shape,
                   shape::axisymmetric_clump, shape::clump) {
  SUBCASE("elastic and frictionless: energy and momentum kept") {
    auto sim = rods_side_by_side<Shape>(1, 0);
    const observables first = observe(sim);
    REQUIRE(first.particle_contacts == 20);
    REQUIRE(first.wall_contacts == 80);
    const double start = mechanical_energy(sim), elastic = sim.contact_elastic_energy().first;
    double worst = 0;
    for (int k = 0; k < 20000; ++k) {
      sim.step();
      if (k % 20 == 0) worst = std::max(worst, std::abs(mechanical_energy(sim) - start));
    }
    // The squeeze's spring energy drives the motion; the error is measured against it.
    MESSAGE(Shape::name, ": energy error ", worst / elastic, " of the initial spring energy");
    CHECK(worst < 0.02 * elastic);
    const vec3 p = observe(sim).linear_momentum;  // no force acts along the rods' axis
    CHECK(std::abs(p.x()) < 1e-12);
  }
  SUBCASE("damped and frictionless: a third rod rests in the groove of two") {
    // Statics in closed form: the top rod's weight W splits into two contact forces at 30
    // degrees from the vertical, so each side wall carries W / (2 sqrt 3); the floor carries 3 W.
    auto sim = rods_side_by_side<Shape>(0.5, 0, false);
    add_along_x(sim, rod<Shape>(20), sim.material_of({0}),
                {0, radius, radius + std::sqrt(3.0) * radius + 1e-4});
    for (int k = 0; k < 40000; ++k) sim.step();
    const double weight = sim.mass({0}) * g;
    double tilt = 0, spin = 0;
    const auto& stored = sim.bodies();  // the top rod is particle 2
    const std::uint32_t first = stored.first_element(sim.slot_of({2}));
    const auto& x = stored.element_positions();
    for (std::uint32_t e = first; e < stored.first_element(sim.slot_of({2}) + 1); ++e)
      tilt = std::max(tilt, std::abs(x[e].z() - x[first].z()));
    for (std::uint32_t b = 0; b < 3; ++b) spin = std::max(spin, sim.angular_velocity({b}).norm());
    const observables o = observe(sim);
    MESSAGE(Shape::name, ": ", o.particle_contacts, " element pairs and ", o.wall_contacts,
            " element-wall contacts; top rod level to ", tilt, " m, spin ", spin, " rad/s");
    CHECK(o.particle_contacts == 40);
    CHECK(o.wall_contacts == 80);
    CHECK(-sim.wall_force(wall_id<wall::plane>{0}).z() == pebble::test::relative(3 * weight, 1e-6));
    CHECK(sim.wall_force(wall_id<wall::plane>{1}).y() ==
          pebble::test::relative(-weight / (2 * std::sqrt(3.0)), 1e-3));
    CHECK(tilt < 1e-9);
    CHECK(spin < 1e-6);
  }
}

namespace {

/// 192 spheres of 10 mm poured into a 50 mm square box and settled; then the bed is watched
/// for `watch` seconds with the energy ledger on. Rolling torques and friction may only take
/// energy: the rolling work never rises, and the mechanical energy (kinetic + gravitational +
/// contact springs) does not grow.
template <class Rolling>
void watch_bed_at_rest(double rolling_friction, double watch) {
  material_id glass{};
  simulation<test::bundle<contact::hertz_mindlin, Rolling, integrate::velocity_verlet, true>> sim(
      test::glass_with({.restitution = 0.5, .friction = 0.5, .rolling_friction = rolling_friction},
                       glass));
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const double spacing = 0.0105;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 12; ++k)
        sim.add(shape::sphere{radius}, glass,
                vec3(0.0075 + i * spacing + 5e-4 * u(random),
                     0.0075 + j * spacing + 5e-4 * u(random), radius + 1e-3 + k * spacing),
                0.05 * vec3(u(random), u(random), u(random)));
  const double side = 0.05;
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, glass);
  for (int axis = 0; axis < 2; ++axis) {
    sim.add_wall(wall::plane{vec3::Zero(), vec3::Unit(axis)}, glass);
    sim.add_wall(wall::plane{side * vec3::Unit(axis), -vec3::Unit(axis)}, glass);
  }
  sim.gravity({0, 0, -g});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.run(1.0);

  // The scale: the potential energy of the bed's spheres each lifted by its radius.
  const double scale = static_cast<double>(sim.size()) * sim.mass({0}) * g * radius;
  std::vector<vec3> start(sim.size());
  for (std::uint32_t b = 0; b < sim.size(); ++b) start[b] = sim.position({b});
  const double energy_before = mechanical_energy(sim);
  double rolling_before = sim.ledger().rolling_work, rolling_rise = 0, energy_rise = 0;
  for (double t = 0; t < watch; t += 0.01) {
    sim.run(0.01);
    rolling_rise = std::max(rolling_rise, sim.ledger().rolling_work - rolling_before);
    rolling_before = sim.ledger().rolling_work;
    energy_rise = std::max(energy_rise, mechanical_energy(sim) - energy_before);
  }
  double moved = 0;
  for (std::uint32_t b = 0; b < sim.size(); ++b)
    moved = std::max(moved, (sim.position({b}) - start[b]).norm());
  const observables after = observe(sim);
  MESSAGE(Rolling::name, ": over ", watch, " s at rest: largest displacement ", moved / radius,
          " R, energy rise ", energy_rise / scale, ", rolling-work rise ", rolling_rise / scale,
          ", kinetic energy at the end ",
          (after.kinetic_translational + after.kinetic_rotational) / scale, " (of N m g R)");
  CHECK(rolling_rise <= 1e-15 * scale);
  CHECK(energy_rise <= 1e-9 * scale);
}

}  // namespace

TEST_CASE("a dense bed at rest gains no energy under any rolling model") {
  watch_bed_at_rest<rolling::none>(0, 0.4);
  watch_bed_at_rest<rolling::constant_torque>(0.1, 0.4);
  watch_bed_at_rest<rolling::rvd>(0.1, 0.4);
  watch_bed_at_rest<rolling::viscous>(2, 0.4);
}

TEST_SUITE("long") {
  TEST_CASE("a dense bed at rest gains no energy under any rolling model, for 4 s") {
    watch_bed_at_rest<rolling::none>(0, 4);
    watch_bed_at_rest<rolling::constant_torque>(0.1, 4);
    watch_bed_at_rest<rolling::rvd>(0.1, 4);
    watch_bed_at_rest<rolling::viscous>(2, 4);
  }
}
