// The scene of the side-by-side comparison with LAMMPS (docs/benchmarks.md), defined once: it
// writes the initial state as a LAMMPS data file for bench/lammps/in.*.lmp, then runs the same
// scene with pebble and prints its timing and settled state.
//
//   bench_lammps_scene <sphere|tri> <seed> <output directory> [steps] [threads]
//
// 4000 bodies on a 20 x 20 x 10 simple cubic lattice of spacing 17 mm, each moved by a random
// offset of up to 1 mm (and, for tri-sphere clumps, turned at random), falling onto the floor
// of a 0.34 x 0.34 m box with plane side walls. Glass-like: density 2500, E = 2.16e8 Pa,
// nu = 0.3, e = 0.5, mu = 0.5, constant rolling torque mu_r = 0.1. Hertz-Mindlin, velocity
// Verlet, dt = 0.2 T_R, skin 1 mm. Built as bench_lammps_scene (scalar contacts) and
// bench_lammps_scene_lanes (PEBBLE_BENCH_LANES: the pair contacts in lanes).
#include <pebble/clumps.hpp>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <support/bundle.hpp>
#include <vector>

namespace {

using namespace pebble;

constexpr double radius = 0.005, box = 0.34, spacing = 0.017, density = 2500;
constexpr int per_side = 20, layers = 10;

struct body_start {
  vec3 position;
  Eigen::Quaterniond orientation;
};

std::vector<body_start> lattice(unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<body_start> out;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < per_side; ++j)
      for (int i = 0; i < per_side; ++i) {
        vec3 jitter;
        do jitter = {u(random), u(random), u(random)};
        while (jitter.squaredNorm() > 1);
        const vec3 x = vec3(i + 0.5, j + 0.5, k + 0.5) * spacing + 1e-3 * jitter;
        const Eigen::Quaterniond q =
            Eigen::Quaterniond(u(random), u(random), u(random), u(random)).normalized();
        out.push_back({x, q});
      }
  return out;
}

/// Three 10 mm spheres on an equilateral triangle of side 5 mm, about their centroid.
std::vector<vec3> tri_offsets() {
  const double side = 0.005, h = side * std::sqrt(3.0) / 2;
  const vec3 c(side / 2, h / 3, 0);
  return {vec3(0, 0, 0) - c, vec3(side, 0, 0) - c, vec3(side / 2, h, 0) - c};
}

/// LAMMPS data file: atom_style sphere (id type diameter density x y z) for spheres,
/// atom_style hybrid sphere molecular (id type x y z diameter density molecule) for clumps.
/// A LAMMPS rigid body weighs the sum of its atoms, which counts the overlaps of a clump's
/// spheres more than once; the atoms of a clump get `atom_density`, chosen so that the body
/// weighs what pebble's clump (the union of its spheres) weighs.
void write_data(const std::filesystem::path& file, const std::vector<body_start>& bodies,
                bool clumps, double atom_density) {
  std::ofstream out(file);
  out.precision(17);
  const std::vector<vec3> offsets = clumps ? tri_offsets() : std::vector<vec3>{vec3::Zero()};
  out << "pebble comparison scene\n\n"
      << bodies.size() * offsets.size() << " atoms\n1 atom types\n\n"
      << "0 " << box << " xlo xhi\n0 " << box << " ylo yhi\n0 " << 0.4 << " zlo zhi\n\nAtoms\n\n";
  std::size_t id = 1;
  for (std::size_t b = 0; b < bodies.size(); ++b)
    for (const vec3& o : offsets) {
      const vec3 x = bodies[b].position + bodies[b].orientation * o;
      if (clumps)
        out << id++ << " 1 " << x.x() << ' ' << x.y() << ' ' << x.z() << ' ' << 2 * radius << ' '
            << atom_density << ' ' << b + 1 << '\n';
      else
        out << id++ << " 1 " << 2 * radius << ' ' << atom_density << ' ' << x.x() << ' ' << x.y()
            << ' ' << x.z() << '\n';
    }
}

#ifndef PEBBLE_BENCH_LANES
#define PEBBLE_BENCH_LANES false
#endif
template <class Shape>
struct config : test::bundle<contact::hertz_mindlin, rolling::constant_torque,
                             integrate::velocity_verlet, false, Shape> {
  static constexpr bool vector_contacts = PEBBLE_BENCH_LANES;
};

template <class Shape, class Add>
void run(const std::vector<body_start>& bodies, Add&& add, long steps, unsigned threads,
         const char* label, std::size_t elements_per_body) {
  materials mats;
  const auto glass = mats.add({.density = density, .young_modulus = 2.16e8, .poisson_ratio = 0.3});
  mats.pair(glass, glass, {.restitution = 0.5, .friction = 0.5, .rolling_friction = 0.1});
  simulation<config<Shape>> sim(mats);
  for (const auto& b : bodies) add(sim, glass, b);
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, glass);
  for (int axis = 0; axis < 2; ++axis) {
    sim.add_wall(wall::plane{vec3::Zero(), vec3::Unit(axis)}, glass);
    sim.add_wall(wall::plane{box * vec3::Unit(axis), -vec3::Unit(axis)}, glass);
  }
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(1e-3);
  sim.threads(threads);
  sim.update_loads();
  std::printf("# %s: %zu bodies, dt = %.4e s, %ld steps, %u threads\n# step kinetic_energy_J\n",
              label, sim.size(), sim.time_step(), steps, threads);
  double seconds = 0;
  for (long done = 0; done < steps;) {
    const long chunk = std::min<long>(2000, steps - done);
    const auto start = std::chrono::steady_clock::now();
    sim.step(static_cast<std::uint64_t>(chunk));
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    done += chunk;
    const observables o = observe(sim);
    std::printf("%ld %.6e\n", done, o.kinetic_translational + o.kinetic_rotational);
  }
  double mean_height = 0;
  for (std::uint32_t b = 0; b < sim.size(); ++b) mean_height += sim.position({b}).z();
  mean_height /= static_cast<double>(sim.size());
  const double body_steps = static_cast<double>(sim.size()) * static_cast<double>(steps);
  std::printf(
      "pebble %s: %u threads, %.3f s for %ld steps, %.4g body-steps/s, %.4g element-steps/s, "
      "mean body height %.5f m\n",
      label, threads, seconds, steps, body_steps / seconds,
      body_steps * static_cast<double>(elements_per_body) / seconds, mean_height);
  // LAMMPS's log reports its "Neighbor list builds" likewise.
  std::printf("# %llu list builds\n", static_cast<unsigned long long>(sim.list_builds()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s <sphere|tri> <seed> <output directory> [steps] [threads]\n",
                 argv[0]);
    return 2;
  }
  const std::string shape_name = argv[1];
  const unsigned seed = static_cast<unsigned>(std::stoul(argv[2]));
  const std::filesystem::path out = argv[3];
  const long steps = argc > 4 ? std::stol(argv[4]) : 20000;
  const unsigned threads = argc > 5 ? static_cast<unsigned>(std::stoul(argv[5])) : 1;
  std::filesystem::create_directories(out);
  const std::vector<body_start> bodies = lattice(seed);
  const bool clumps = shape_name == "tri";
  if (!clumps && shape_name != "sphere") {
    std::fprintf(stderr, "shape must be sphere or tri, not '%s'\n", shape_name.c_str());
    return 2;
  }
  const auto data = out / (shape_name + "_" + std::to_string(seed) + ".data");
  if (clumps) {
    std::vector<shape::element> e;
    for (const vec3& o : tri_offsets()) e.push_back({o, radius});
    const shape::clump tri("tri-sphere", e);
    const double sphere_volume = 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
    write_data(data, bodies, true, tri.mass(density) / (3 * sphere_volume));
    run<shape::clump>(
        bodies,
        [&](auto& sim, material_id m, const body_start& b) {
          sim.add(tri, m, b.position, b.orientation * tri.frame());
        },
        steps, threads, "tri-sphere clumps", 3);
  } else {
    write_data(data, bodies, false, density);
    run<shape::sphere>(
        bodies,
        [&](auto& sim, material_id m, const body_start& b) {
          sim.add(shape::sphere{radius}, m, b.position);
        },
        steps, threads, "spheres", 1);
  }
}
