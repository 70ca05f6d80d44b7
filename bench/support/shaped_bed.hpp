#pragma once
// Settled beds of spheres, axisymmetric clumps or general clumps, for comparing their cost: the
// same scene as bench/support/settled_bed.hpp (glass, a box of plane walls, dt = 0.2 T_R of the
// elements) with N bodies of one shape, poured from a lattice with random orientations, settled
// once and cached (centre and orientation of every body).
#include <pebble/clumps.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <support/bundle.hpp>
#include <support/settled_bed.hpp>
#include <vector>

namespace pebble::bench {

template <class Shape>
using shaped_config =
    test::bundle<contact::hertz_mindlin, rolling::none, integrate::velocity_verlet, false, Shape>;

/// Three 10 mm spheres on an equilateral triangle of side 5 mm (the clump of the LAMMPS
/// comparison scene).
inline shape::clump tri_sphere() {
  const double r = 0.005, side = 0.005;
  return shape::clump(
      "tri-sphere",
      {{{0, 0, 0}, r}, {{side, 0, 0}, r}, {{side / 2, side * std::sqrt(3.0) / 2, 0}, r}});
}

/// Three 10 mm spheres on a line, 5 mm apart: an axisymmetric shape for both clump kinds.
inline std::vector<shape::axial_element> rod_layout() {
  return {{-0.005, 0.005}, {0, 0.005}, {0.005, 0.005}};
}
inline shape::axisymmetric_clump rod_axisymmetric() {
  return shape::axisymmetric_clump("rod", rod_layout());
}
inline shape::clump rod_general() {
  std::vector<shape::element> e;
  for (const auto& a : rod_layout()) e.push_back({vec3(a.offset, 0, 0), a.radius});
  return shape::clump("rod", e);
}

struct placed_body {
  vec3 position;
  Eigen::Quaterniond orientation;  // body frame to space (for an axisymmetric clump: x to its axis)
};

struct shaped_bed {
  double box = 0;
  std::vector<placed_body> bodies;
};

/// The orientation `add` takes for a body of shape S placed with rotation q of its input frame.
inline vec3 orientation_for(const shape::axisymmetric_clump&, const Eigen::Quaterniond& q) {
  return q * vec3::UnitX();
}
inline Eigen::Quaterniond orientation_for(const shape::clump& c, const Eigen::Quaterniond& q) {
  return q * c.frame();
}

template <class Sim, class Shape>
void add_body(Sim& sim, const Shape& s, material_id m, const placed_body& b,
              const vec3& velocity = vec3::Zero()) {
  if constexpr (std::is_same_v<Shape, shape::sphere>)
    sim.add(s, m, b.position, velocity);
  else
    sim.add(s, m, b.position, orientation_for(s, b.orientation), velocity);
}

/// Pours n bodies of shape s from a jittered lattice with random orientations and settles them.
template <class Shape>
shaped_bed settle_shaped(const Shape& s, std::size_t n, double spacing) {
  const int per_row = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n) / 8)));
  shaped_bed bed;
  bed.box = per_row * spacing;
  bed_materials m;
  simulation<shaped_config<Shape>> sim(m.mats);
  add_box(sim, bed.box, m.wall);
  std::mt19937 rng(static_cast<unsigned>(n) + 7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t layer = i / (per_row * per_row), k = i % (per_row * per_row);
    const vec3 x((static_cast<double>(k % per_row) + 0.5) * spacing,
                 (static_cast<double>(k / per_row) + 0.5) * spacing,
                 (static_cast<double>(layer) + 0.55) * spacing);
    const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    // Random velocities break the lattice: the bed packs randomly, not in columns.
    add_body(sim, s, m.glass, {x, q}, vec3(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)));
  }
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(0.1 * bead_diameter);
  settle(sim, 0.3, 3.0);
  for (std::uint32_t i = 0; i < sim.size(); ++i) {
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    if constexpr (std::is_same_v<Shape, shape::axisymmetric_clump>)
      q = Eigen::Quaterniond::FromTwoVectors(vec3::UnitX(), sim.orientation({i}));
    else if constexpr (std::is_same_v<Shape, shape::clump>)
      q = sim.orientation({i}) * s.frame().conjugate();
    bed.bodies.push_back({sim.position({i}), q});
  }
  return bed;
}

/// The settled bed of n bodies of shape s, cached under `name`.
template <class Shape>
shaped_bed settled_shaped_bed(const std::string& name, const Shape& s, std::size_t n,
                              double spacing) {
  const std::filesystem::path file =
      std::filesystem::path(PEBBLE_BENCH_CACHE_DIR) / (name + "_" + std::to_string(n) + ".txt");
  shaped_bed bed;
  if (std::ifstream in(file); in) {
    in >> bed.box;
    placed_body b;
    while (in >> b.position.x() >> b.position.y() >> b.position.z() >> b.orientation.w() >>
           b.orientation.x() >> b.orientation.y() >> b.orientation.z())
      bed.bodies.push_back(b);
    if (bed.bodies.size() == n) return bed;
  }
  bed = settle_shaped(s, n, spacing);
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file);
  out.precision(17);
  out << bed.box << '\n';
  for (const auto& b : bed.bodies)
    out << b.position.transpose() << ' ' << b.orientation.w() << ' ' << b.orientation.x() << ' '
        << b.orientation.y() << ' ' << b.orientation.z() << '\n';
  return bed;
}

/// A simulator of shape S holding the bed (of configuration Config: rolling none by default).
template <class Shape, class Config = shaped_config<Shape>>
simulation<Config> load_shaped(const shaped_bed& bed, const Shape& s, const bed_materials& m) {
  simulation<Config> sim(m.mats);
  add_box(sim, bed.box, m.wall);
  for (const auto& b : bed.bodies) add_body(sim, s, m.glass, b);
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(0.1 * bead_diameter);
  return sim;
}

}  // namespace pebble::bench
