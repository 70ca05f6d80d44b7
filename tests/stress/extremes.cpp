// Extreme loads at the recommended step (0.2 T_R unless stated): stiff contacts up to
// E = 1e11 Pa, impacts at 50 m/s, a bed compressed deeply between walls until the library stops
// it, and a mixture of sizes 10 : 1. Each checks physics against a reference, and what fails
// fails with an error naming the step and particle.
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <stress/crystal.hpp>
#include <support/approx.hpp>
#include <support/errors.hpp>
#include <support/impact.hpp>
#include <support/reference.hpp>

namespace {

using namespace pebble;
using hertz = test::bundle<contact::hertz_mindlin>;

constexpr double radius = 0.005, density = 2500;

double sphere_mass(double r) {
  return density * 4.0 / 3.0 * M_PI * r * r * r;
}

/// Glass-like spheres of Young's modulus E with restitution e and no friction.
struct spheres_of {
  materials mats;
  material_id body;
  explicit spheres_of(double young, double e) {
    body = mats.add({.density = density, .young_modulus = young, .poisson_ratio = 0.3});
    mats.pair(body, body, {.restitution = e, .friction = 0});
  }
};

}  // namespace

TEST_CASE("stiff contacts: binary Hertz impacts up to E = 1e11 Pa at 0.2 T_R") {
  // Steps per contact grow as E^0.1 at a fixed fraction of T_R, so the error must not grow
  // with stiffness; tolerances: 2 % on peak overlap, 0.01 on e. (The contact time is not
  // checked here: measured from touch to separation at 14 to 26 steps per contact it is 22 %
  // longer than the reference's, which ends where the force vanishes; docs/stability.md.)
  for (double young : {2.16e8, 1e9, 1e10, 1e11}) {
    CAPTURE(young);
    const spheres_of s(young, 0.5);
    const double e_star = young / (2 * (1 - 0.09)), m_star = sphere_mass(radius) / 2, v = 1;
    const double rayleigh = rayleigh_time(s.mats[s.body], radius);
    const double guess = undamped_hertz_impact(e_star, radius / 2, m_star, v).contact_time;
    const auto ref = test::reference_impact(test::hertz_normal_law(e_star, radius / 2, m_star, 0.5),
                                            m_star, v, guess);
    // The reference integrates EDEM's damping formula, which the law then takes literally.
    const auto got = test::run_impact<hertz>({.damping = contact::damping_rule::edem_formula},
                                             s.mats, s.body, std::nullopt, v, 0.2 * rayleigh);
    MESSAGE("E = ", young, ": ", ref.contact_time / (0.2 * rayleigh), " steps per contact");
    CHECK(got.max_overlap == pebble::test::relative(ref.max_overlap, 0.02));
    CHECK(std::abs(got.restitution - ref.restitution) < 0.01);
  }
}

TEST_CASE("fast impacts: a glass sphere onto a steel plane at 50 m/s") {
  materials mats;
  const auto glass = mats.add({.density = density, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  const auto steel = mats.add({.density = 7800, .young_modulus = 2.1e11, .poisson_ratio = 0.3});
  mats.pair(glass, glass, {.restitution = 0.5, .friction = 0});
  mats.pair(glass, steel, {.restitution = 0.5, .friction = 0});
  const double v = 50, mass = sphere_mass(radius);
  const double e_star = 1 / ((1 - 0.09) / mats[glass].young_modulus + (1 - 0.09) / 2.1e11);
  const double guess = undamped_hertz_impact(e_star, radius, mass, v).contact_time;
  const auto ref =
      test::reference_impact(test::hertz_normal_law(e_star, radius, mass, 0.5), mass, v, guess);
  const double rayleigh = rayleigh_time(mats[glass], radius);
  MESSAGE("peak overlap ", ref.max_overlap / radius, " R; ", ref.contact_time / (0.2 * rayleigh),
          " steps per contact at 0.2 T_R");
  // The contact is 2.2 times shorter than at 1 m/s: at 0.2 T_R it spans few steps, the outcome
  // is coarse but bounded (tolerances 5 % on overlap, 0.03 on e); a step from the contact time
  // at the impact speed (hertz_contact_time / 200) restores 0.5 %.
  const contact::hertz_mindlin edem{.damping = contact::damping_rule::edem_formula};  // as ref
  const auto coarse = test::run_impact<hertz>(edem, mats, glass, steel, v, 0.2 * rayleigh);
  MESSAGE("at 0.2 T_R: peak overlap ", coarse.max_overlap / ref.max_overlap - 1, " off, e ",
          coarse.restitution, " against ", ref.restitution);
  CHECK(coarse.max_overlap == pebble::test::relative(ref.max_overlap, 0.05));
  CHECK(std::abs(coarse.restitution - ref.restitution) < 0.03);
  const auto fine = test::run_impact<hertz>(edem, mats, glass, steel, v, ref.contact_time / 200);
  CHECK(fine.max_overlap == pebble::test::relative(ref.max_overlap, 0.005));
  CHECK(std::abs(fine.restitution - ref.restitution) < 1e-3);
}

TEST_CASE("deep compression of a bed between walls, until the library stops it") {
  // A 4 x 4 x 6 column lattice of glass spheres under gravity in a box whose frictionless side
  // walls carry no load; the ceiling moves down at 0.2 m/s.
  materials mats;
  const auto glass = mats.add({.density = density, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  const auto smooth = mats.add({.density = density, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  mats.pair(glass, glass, {.restitution = 0.5, .friction = 0.5});
  mats.pair(glass, smooth, {.restitution = 0.5, .friction = 0});
  simulation<hertz> sim(mats);
  const double d = 2 * radius, gap = 2e-4;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> jitter(-1e-5, 1e-5);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 6; ++k)
        sim.add(shape::sphere{radius}, glass,
                vec3(radius + gap + i * (d + gap) + jitter(random),
                     radius + gap + j * (d + gap) + jitter(random), radius + k * d));
  const double side = 4 * (d + gap) + gap, height = 6 * d;
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, smooth);
  const auto floor = wall_id<wall::plane>{0};
  for (int axis = 0; axis < 2; ++axis) {
    const vec3 n = vec3::Unit(axis);
    sim.add_wall(wall::plane{vec3::Zero(), n}, smooth);
    sim.add_wall(wall::plane{side * n, -n}, smooth);
  }
  const auto ceiling = sim.add_wall(wall::plane{{0, 0, height}, {0, 0, -1}}, smooth);
  sim.set_wall_velocity(ceiling, {0, 0, -0.2});
  const double g = 9.81, weight = 96 * sphere_mass(radius) * g;
  sim.gravity({0, 0, -g});
  sim.time_step(0.2 * sim.rayleigh_time_step());

  // 3 % strain, then held until the bed is at rest: the floor carries the ceiling's load plus
  // the weight (within 1 % of the ceiling's load).
  while (sim.wall(ceiling).point.z() > 0.97 * height) sim.step();
  sim.set_wall_velocity(ceiling, vec3::Zero());
  for (int k = 0; k < 20000; ++k) sim.step();
  const double load = sim.wall_force(ceiling).z();
  MESSAGE("ceiling load at 3 % strain: ", load, " N; largest overlap ",
          observe(sim).max_overlap / radius, " R");
  CHECK(load > 100 * weight);
  CHECK(-sim.wall_force(floor).z() == pebble::test::relative(load + weight, 0.01));

  // Further down, the overlaps grow, and with them the Hertz stiffness, until the step is
  // past the contacts' stability limit and the energy grows (a body spins ten times faster
  // than the scene can make it) or an overlap passes overlap_limit (0.5 R): the run stops with
  // an error naming the step and the particles, never with garbage.
  sim.set_wall_velocity(ceiling, {0, 0, -0.2});
  const std::string message = test::message_of<simulation_error>([&] {
    while (sim.wall(ceiling).point.z() > 0) sim.step();
  });
  MESSAGE(message);
  CHECK((test::contains(message, "runaway overlap at step ") ||
         test::contains(message, "runaway speed at step ")));
  CHECK(test::contains(message, "particle #"));
}

TEST_CASE("a mixture of sizes 10 : 1 keeps every contact and its energy") {
  // Eight spheres of 3.5 mm and, packed around them on a precompressed lattice, spheres of
  // 0.35 mm, elastic and frictionless, no gravity, in a 16 mm box: the cells are sized by the
  // large spheres, so each holds hundreds of small ones.
  material_id glass{};
  simulation<hertz> sim(test::elastic_glass(glass));
  const double big = 0.0035, small = 0.00035, box = 0.016, spacing = 2 * small * (1 - 1e-3);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto velocity = [&]() -> vec3 { return 0.2 * vec3(u(random), u(random), u(random)); };
  std::vector<vec3> centres;
  for (int i = 0; i < 8; ++i) {
    centres.push_back(0.008 * vec3(i % 2, i / 2 % 2, i / 4) + vec3::Constant(0.004));
    sim.add(shape::sphere{big}, glass, centres.back(), velocity());
  }
  for (double x = small; x < box - small; x += spacing)
    for (double y = small; y < box - small; y += spacing)
      for (double z = small; z < box - small; z += spacing) {
        const vec3 p(x, y, z);
        bool clear = true;
        for (const vec3& c : centres) clear = clear && (p - c).norm() > big + small;
        if (clear) sim.add(shape::sphere{small}, glass, p, velocity());
      }
  for (int axis = 0; axis < 3; ++axis) {
    const vec3 n = vec3::Unit(axis);
    sim.add_wall(wall::plane{vec3::Zero(), n}, glass);
    sim.add_wall(wall::plane{box * n, -n}, glass);
  }
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.update_loads();
  const double start = test::total_energy(sim);
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    sim.step();
    if (k % 50 == 0) worst = std::max(worst, std::abs(test::total_energy(sim) - start) / start);
  }
  // Every touching pair, counted by brute force over all pairs, is one the library holds.
  std::size_t touching = 0, with_big = 0;
  for (std::uint32_t i = 0; i < sim.size(); ++i)
    for (std::uint32_t j = i + 1; j < sim.size(); ++j)
      if ((sim.position({j}) - sim.position({i})).norm() < sim.radius({i}) + sim.radius({j})) {
        ++touching;
        with_big += i < 8;
      }
  MESSAGE(sim.size(), " spheres, ", touching, " touching pairs (", with_big,
          " with a large sphere), energy deviation ", worst);
  CHECK(touching > 200);
  CHECK(with_big > 20);
  CHECK(observe(sim).particle_contacts == touching);
  CHECK(worst < 0.01);
}
