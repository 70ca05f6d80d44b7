#pragma once
// The benchmark scene: a settled bed of N glass beads (d = 10 mm +- 10 %, Zhou et al. 2002) in a
// square box with plane walls, about eight layers deep. Settling takes minutes for large N, so a
// bed is computed once with pebble (Hertz-Mindlin, no rolling) and cached as text.
#include <pebble/pebble.hpp>

#include <baseline/hertz_bed.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace pebble::bench {

struct bed {
  double box = 0;  ///< side of the square box [m]
  std::vector<vec3> position;
  std::vector<double> radius;
};

inline constexpr double bead_diameter = 0.01;

/// Materials of the scene: glass beads and glass walls.
struct bed_materials {
  materials mats;
  material_id glass, wall;
  bed_materials() {
    glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
    wall = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
    mats.pair(glass, glass, {.restitution = 0.5, .friction = 0.4, .rolling_friction = 0.02});
    mats.pair(glass, wall, {.restitution = 0.25, .friction = 0.6, .rolling_friction = 0.02});
  }
};

/// Adds the five walls of the open box of side `box` (floor at z = 0).
template <class Sim>
void add_box(Sim& sim, double box, material_id wall) {
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, wall);
  sim.add_wall(wall::plane{{0, 0, 0}, {1, 0, 0}}, wall);
  sim.add_wall(wall::plane{{box, 0, 0}, {-1, 0, 0}}, wall);
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 1, 0}}, wall);
  sim.add_wall(wall::plane{{0, box, 0}, {0, -1, 0}}, wall);
}

struct bed_config : defaults {
  using walls = pebble::walls<wall::plane>;
};

/// Runs until the mean kinetic energy per body is below 1e-9 J (speeds of about a millimetre per
/// second), but at least `least` and at most `most` seconds.
template <class Sim>
void settle(Sim& sim, double least, double most) {
  while (sim.time() < most) {
    sim.run(0.01);
    const observables o = observe(sim);
    if ((o.kinetic_translational + o.kinetic_rotational) / static_cast<double>(sim.size()) < 1e-9 &&
        sim.time() > least)
      return;
  }
}

/// The hand-written baseline holding the bed, with the composed simulator's constants (pair
/// coefficients, time step, skin, gravity) read from `sim`.
template <class Sim>
hertz_baseline baseline_for(const bed& b, const bed_materials& m, const Sim& sim,
                            bool lanes = false) {
  const auto& pp = sim.pairs()(m.glass.index, m.glass.index);
  const auto& pw = sim.pairs()(m.glass.index, m.wall.index);
  const std::vector<hertz_baseline::plane> walls{{{0, 0, 0}, {0, 0, 1}},
                                                 {{0, 0, 0}, {1, 0, 0}},
                                                 {{b.box, 0, 0}, {-1, 0, 0}},
                                                 {{0, 0, 0}, {0, 1, 0}},
                                                 {{0, b.box, 0}, {0, -1, 0}}};
  return hertz_baseline(b.position, b.radius, 2500, hertz_baseline::constants_of(pp.contact),
                        hertz_baseline::constants_of(pw.contact), walls, sim.gravity(),
                        sim.time_step(), sim.skin(), lanes);
}

inline bed settle_bed(std::size_t n) {
  const double d = bead_diameter, spacing = 1.05 * d;
  const int per_row = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n) / 8)));
  bed b;
  b.box = per_row * spacing;
  bed_materials m;
  simulation<bed_config> sim(m.mats);
  add_box(sim, b.box, m.wall);
  std::mt19937 rng(static_cast<unsigned>(n));
  std::uniform_real_distribution<double> jitter(-0.02 * d, 0.02 * d), size(0.9, 1.1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t layer = i / (per_row * per_row), k = i % (per_row * per_row);
    const vec3 x((static_cast<double>(k % per_row) + 0.5) * spacing + jitter(rng),
                 (static_cast<double>(k / per_row) + 0.5) * spacing + jitter(rng),
                 (static_cast<double>(layer) + 0.55) * spacing);
    sim.add(shape::sphere{0.5 * d * size(rng)}, m.glass, x);
  }
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(0.1 * d);
  settle(sim, 0.2, 2.0);
  for (std::uint32_t i = 0; i < sim.size(); ++i) {
    b.position.push_back(sim.position({i}));
    b.radius.push_back(sim.radius({i}));
  }
  return b;
}

/// The settled bed of n beads, from the cache directory if it was computed before.
inline bed settled_bed(std::size_t n) {
  const std::filesystem::path dir = PEBBLE_BENCH_CACHE_DIR;
  const std::filesystem::path file = dir / ("bed_" + std::to_string(n) + ".txt");
  bed b;
  if (std::ifstream in(file); in) {
    in >> b.box;
    vec3 x;
    double r;
    while (in >> x.x() >> x.y() >> x.z() >> r) {
      b.position.push_back(x);
      b.radius.push_back(r);
    }
    if (b.position.size() == n) return b;
  }
  b = settle_bed(n);
  std::filesystem::create_directories(dir);
  std::ofstream out(file);
  out.precision(17);
  out << b.box << '\n';
  for (std::size_t i = 0; i < n; ++i)
    out << b.position[i].x() << ' ' << b.position[i].y() << ' ' << b.position[i].z() << ' '
        << b.radius[i] << '\n';
  return b;
}

/// A simulator of configuration Cfg holding the bed, at dt = 0.2 T_R, skin 0.1 d, with the
/// bodies kept in the bed's order (no spatial sorting): the hand-written baseline keeps that
/// order, and the two must do the same work.
template <class Cfg, class Contact = typename Cfg::contact>
simulation<Cfg> load_bed(const bed& b, const bed_materials& m, Contact law = {}) {
  simulation<Cfg> sim(m.mats, law);
  add_box(sim, b.box, m.wall);
  for (std::size_t i = 0; i < b.position.size(); ++i)
    sim.add(shape::sphere{b.radius[i]}, m.glass, b.position[i]);
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(0.1 * bead_diameter);
  sim.sort_interval(0);
  return sim;
}

}  // namespace pebble::bench
