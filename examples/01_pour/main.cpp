// Glass beads poured into a box (the particle set of Zhou et al. 2002): spheres of 10 mm +- 10 %
// start on a jittered lattice, fall under gravity and settle on the floor. The program reports
// the packing fraction of the settled bed, writes VTK frames for ParaView, a CSV of the
// observables, a side-view picture (SVG), and times itself.
//
//   example_01_pour [--particles N] [--time seconds] [--out directory]
//                   [--checkpoint-minutes M] [--resume]
// Ctrl-C writes a checkpoint and ends; --resume continues from it (common/checkpointed_run.hpp).
#include <pebble/pebble.hpp>

#include <algorithm>
#include <chrono>
#include <common/checkpointed_run.hpp>
#include <common/run_options.hpp>
#include <common/side_view.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

struct glass_beads : pebble::defaults {
  using contact = pebble::contact::hertz_mindlin;
  using rolling = pebble::rolling::rvd;
  using walls = pebble::walls<pebble::wall::plane>;
};

}  // namespace

int main(int argc, char** argv) {
  const examples::run_options opt =
      examples::parse_run_options(argc, argv, {2000, 1.2, "out/01_pour"});
  std::filesystem::create_directories(opt.out);

  // Zhou et al. (2002): d = 10 mm, rho = 2500 kg/m3, G = 8.31e7 Pa, nu = 0.3. Their rolling
  // friction is a length (0.05 mm particle-particle, 0.1 mm particle-wall); RVD takes it divided
  // by R* (2.5 mm and 5 mm), 0.02 in both cases.
  pebble::materials mats;
  const auto glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  const auto wall = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  mats.pair(glass, glass, {.restitution = 0.5, .friction = 0.4, .rolling_friction = 0.05 / 2.5});
  mats.pair(glass, wall, {.restitution = 0.25, .friction = 0.6, .rolling_friction = 0.1 / 5.0});

  const double d = 0.01, box = 0.1, spacing = 1.15 * d;
  pebble::simulation<glass_beads> sim{mats};
  sim.gravity({0, 0, -9.81});
  sim.add_wall(pebble::wall::plane{{0, 0, 0}, {0, 0, 1}}, wall);
  sim.add_wall(pebble::wall::plane{{0, 0, 0}, {1, 0, 0}}, wall);
  sim.add_wall(pebble::wall::plane{{box, 0, 0}, {-1, 0, 0}}, wall);
  sim.add_wall(pebble::wall::plane{{0, 0, 0}, {0, 1, 0}}, wall);
  sim.add_wall(pebble::wall::plane{{0, box, 0}, {0, -1, 0}}, wall);

  std::mt19937 rng(2002);
  std::uniform_real_distribution<double> jitter(-0.1 * d, 0.1 * d), size(0.9, 1.1);
  const int per_row = static_cast<int>(box / spacing);
  for (int i = 0; i < opt.particles; ++i) {
    const int layer = i / (per_row * per_row), in_layer = i % (per_row * per_row);
    const pebble::vec3 x((in_layer % per_row + 0.5) * spacing + 0.5 * jitter(rng),
                         (in_layer / per_row + 0.5) * spacing + 0.5 * jitter(rng),
                         (layer + 0.6) * spacing);
    sim.add(pebble::shape::sphere{0.5 * d * size(rng)}, glass, x, {jitter(rng), jitter(rng), 0});
  }
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(0.1 * d);

  const auto start = std::chrono::steady_clock::now();
  auto frames = pebble::every(0.05, pebble::io::vtk_writer{opt.out / "pour"});
  auto series = pebble::every(0.01, pebble::io::csv_writer{opt.out / "observables.csv"});
  examples::run_checkpointed(sim, opt.checkpoints(), opt.time, frames, series);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Packing fraction by centre counting in a core region clear of the walls and of the free
  // surface by two diameters.
  double top = 0;
  for (std::uint32_t i = 0; i < sim.size(); ++i)
    top = std::max(top, sim.position({i}).z() + sim.radius({i}));
  const pebble::core_packing packing = pebble::core_packing_fraction(sim, box, 2 * d);
  const pebble::observables o = pebble::observe(sim);
  const pebble::vec3 floor_force = sim.wall_force(pebble::wall_id<pebble::wall::plane>{0});
  double weight = 0;
  for (std::uint32_t i = 0; i < sim.size(); ++i) weight += sim.mass({i}) * 9.81;

  examples::write_side_view(sim, box, top + d, opt.out / "side_view.svg");
  std::printf("pebble example 01: %zu glass beads poured into a %.0f mm box, %.2f s simulated\n",
              sim.size(), box * 1e3, sim.time());
  std::printf("  packing fraction (core region)   %.3f\n", packing.fraction);
  std::printf("  bed height (95th pct centre)     %.1f mm\n", packing.surface * 1e3);
  const double n = static_cast<double>(sim.size());
  std::printf(
      "  contacts per particle            %.2f\n",
      (2.0 * static_cast<double>(o.particle_contacts) + static_cast<double>(o.wall_contacts)) / n);
  std::printf(
      "  floor force / weight             %.3f (the side walls carry the rest by friction)\n",
      -floor_force.z() / weight);
  std::printf("  kinetic energy                   %.3g J\n",
              o.kinetic_translational + o.kinetic_rotational);
  std::printf("  largest overlap                  %.2g mm (%.2f %% of d)\n", o.max_overlap * 1e3,
              100 * o.max_overlap / d);
  std::printf("  wall time %.2f s, %.3g particle-steps/s, %llu steps, %llu list builds\n", seconds,
              n * static_cast<double>(sim.steps()) / seconds,
              static_cast<unsigned long long>(sim.steps()),
              static_cast<unsigned long long>(sim.list_builds()));
  std::printf("  wrote %s/pour.pvd (ParaView), observables.csv, side_view.svg\n",
              opt.out.string().c_str());
  return 0;
}
