#pragma once
// A box of bodies packed tighter than their size: every body is pushed by its neighbours and
// the walls from the first step. Shared by the threads and sorting tests.
#include <pebble/clumps.hpp>

#include <Eigen/Geometry>

#include <array>
#include <random>
#include <support/scenes.hpp>
#include <type_traits>

namespace pebble::test {

/// The bundle of the packed-box tests: friction and rolling resistance, so that every contact
/// carries a history.
template <class Shape, class Integrator = integrate::velocity_verlet, bool Ledger = false>
using packed_config =
    bundle<contact::hertz_mindlin, rolling::constant_torque, Integrator, Ledger, Shape>;

template <class Shape>
Shape body_shape() {
  if constexpr (std::is_same_v<Shape, shape::sphere>)
    return shape::sphere{0.004};
  else if constexpr (std::is_same_v<Shape, shape::axisymmetric_clump>)
    return shape::axisymmetric_clump("rod", {{-0.003, 0.003}, {0, 0.0035}, {0.003, 0.003}});
  else
    return shape::clump("ell",
                        {{{0, 0, 0}, 0.003}, {{0.004, 0, 0}, 0.003}, {{0, 0.004, 0.001}, 0.0025}});
}

/// Lattice spacing: a little below the body's extent, so that neighbours press on each other.
template <class Shape>
constexpr double spacing_of() {
  if constexpr (std::is_same_v<Shape, shape::sphere>)
    return 0.0076;
  else
    return 0.0112;
}

template <class Shape>
auto random_orientation(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  if constexpr (std::is_same_v<Shape, shape::axisymmetric_clump>)
    return vec3(q * vec3::UnitX());
  else
    return q;
}

/// cells[0] x cells[1] x cells[2] bodies (default 6 x 6 x 10) on a lattice of `spacing`
/// (default: tighter than their size), added layer by layer (x fastest), in a box with a floor
/// and four side walls, thrown down and spinning.
template <class Cfg>
simulation<Cfg> packed_box(const glass_and_wall& m, std::array<int, 3> cells = {6, 6, 10},
                           double spacing = spacing_of<typename Cfg::shape>()) {
  using Shape = typename Cfg::shape;
  simulation<Cfg> sim(m.mats);
  const Shape s = body_shape<Shape>();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-1e-4, 1e-4);
  for (int k = 0; k < cells[2]; ++k)
    for (int j = 0; j < cells[1]; ++j)
      for (int i = 0; i < cells[0]; ++i) {
        const vec3 x =
            vec3(i + 0.5, j + 0.5, k + 0.5) * spacing + vec3(jitter(rng), jitter(rng), jitter(rng));
        const vec3 v(0.1 * jitter(rng) / 1e-4, 0, -0.2);
        if constexpr (std::is_same_v<Shape, shape::sphere>)
          sim.add(s, m.glass, x, v, vec3(0, 30, 0));
        else
          sim.add(s, m.glass, x, random_orientation<Shape>(rng), v, vec3(0, 30, 0));
      }
  sim.add_wall(wall::plane{vec3::Zero(), vec3::UnitZ()}, m.steel);
  for (int axis = 0; axis < 2; ++axis) {
    sim.add_wall(wall::plane{vec3::Zero(), vec3::Unit(axis)}, m.steel);
    sim.add_wall(wall::plane{cells[axis] * spacing * vec3::Unit(axis), -vec3::Unit(axis)}, m.steel);
  }
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.1 * sim.rayleigh_time_step());
  return sim;
}

}  // namespace pebble::test
