// A sphere dropped on a plane must come to rest on it.
#include <pebble/pebble.hpp>

#include <cmath>
#include <cstdio>

struct scene : pebble::defaults {
  using walls = pebble::walls<pebble::wall::plane>;
};

int main() {
  pebble::materials mats;
  const auto glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  mats.pair(glass, glass, {.restitution = 0.5, .friction = 0.4});
  pebble::simulation<scene> sim{mats};
  sim.gravity({0, 0, -9.81});
  sim.add_wall(pebble::wall::plane{{0, 0, 0}, {0, 0, 1}}, glass);
  sim.add(pebble::shape::sphere{0.005}, glass, {0, 0, 0.02});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.run(0.5);
  const double z = sim.position({0}).z();
  std::printf("resting at z = %.6f m\n", z);
  return std::abs(z - 0.005) < 1e-4 ? 0 : 1;
}
