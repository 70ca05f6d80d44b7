#pragma once
// The stress scenes' common body: an elastic, frictionless crystal of n^3 glass spheres on a
// simple cubic lattice, precompressed inside a box of six glass planes, with random velocities
// and no gravity. Its exact dynamics conserve the total energy (kinetic + contact springs), so
// any growth is the integrator's, and at too large a step that growth is exponential.
#include <pebble/pebble.hpp>

#include <random>
#include <support/bundle.hpp>

namespace pebble::test {

struct crystal_spec {
  int per_side = 5;
  double radius = 0.005;         ///< m
  double precompression = 1e-3;  ///< overlap of lattice neighbours / diameter
  double speed = 0.5;            ///< largest initial speed [m/s]
  unsigned seed = 1;
};

/// Glass of PHYSICS.md, one material for particles and walls, with the given pair parameters.
inline materials glass_with(const pair_parameters& pair, material_id& glass) {
  materials mats;
  glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  mats.pair(glass, glass, pair);
  return mats;
}

/// The crystal's glass: e = 1, no friction.
inline materials elastic_glass(material_id& glass) {
  return glass_with({.restitution = 1, .friction = 0, .rolling_friction = 0}, glass);
}

/// The law under test with its parameters: Hookean stiffness from the spec's speed (an impact
/// at that speed has the Hertz peak overlap), Hertz-Mindlin as it is.
template <class Contact>
Contact law_for(double design_speed) {
  if constexpr (std::is_same_v<Contact, contact::hookean>)
    return contact::hookean{.design_speed = design_speed};
  else
    return Contact{};
}

/// Sphere centres at r + i s (s = 2 r (1 - precompression)); each wall overlaps the outer
/// layer by r precompression, half the neighbours' overlap.
template <class Config>
void fill_crystal(simulation<Config>& sim, material_id glass, const crystal_spec& c) {
  const double r = c.radius, spacing = 2 * r * (1 - c.precompression);
  std::mt19937 random(c.seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < c.per_side; ++i)
    for (int j = 0; j < c.per_side; ++j)
      for (int k = 0; k < c.per_side; ++k) {
        vec3 v;
        do v = {u(random), u(random), u(random)};
        while (v.squaredNorm() > 1);
        sim.add(shape::sphere{r}, glass, vec3(i, j, k) * spacing + vec3::Constant(r), c.speed * v);
      }
  const double lo = r * c.precompression, hi = r + (c.per_side - 1) * spacing + r - lo;
  for (int axis = 0; axis < 3; ++axis) {
    const vec3 n = vec3::Unit(axis);
    sim.add_wall(wall::plane{lo * n, n}, glass);
    sim.add_wall(wall::plane{hi * n, -n}, glass);
  }
}

/// Kinetic energy plus the energy held by the contact springs [J].
template <class Simulation>
double total_energy(const Simulation& sim) {
  const observables o = observe(sim);
  const auto [normal, tangential] = sim.contact_elastic_energy();
  return o.kinetic_translational + o.kinetic_rotational + normal + tangential;
}

}  // namespace pebble::test
