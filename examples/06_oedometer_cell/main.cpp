// The oedometer cell of the cyclic-compression study in docs/walls.md: a cylinder 10 mm across
// on a fixed base, filled by pouring sand grains (spheres, diameters uniform in 0.19 to 0.5 mm,
// the paper's Table 1 and 2 with the modulus scaled down to E' = 4.62 MPa), then loaded by a
// stamp, seated on the bed, driven along half sine waves of U_max = 0.15 mm, 0.1 s each. The
// program writes the stamp's mean force per millisecond (wall_load_writer), the relative
// pressure p = P / E' and the void ratio e = (V - V_grains) / V_grains with V the volume under
// the stamp, and prints each cycle's peak pressure and the void ratio of the bed after it (V up
// to the bed's surface, the mean top of its highest 5 % of grains: its densification from cycle
// to cycle).
//
//   example_06_oedometer_cell [--particles N] [--time seconds of loading] [--out directory]
//                             [--checkpoint-minutes M] [--resume]
// The run has three phases, pour, seat and load; Ctrl-C writes a checkpoint of the one running
// and ends, and --resume continues it (common/checkpointed_run.hpp).
//
// The paper pours 10428 grains into a 5 mm high cell; the default here is a smaller bed (a
// particle count, not a height, is what the options set), the stamp starting on the bed's top.
#include <pebble/pebble.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <common/checkpointed_run.hpp>
#include <common/run_options.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace {

struct oedometer : pebble::defaults {
  using contact = pebble::contact::hertz_mindlin;
  using walls = pebble::walls<pebble::wall::cylinder, pebble::wall::disc>;
};
using cell_simulation = pebble::simulation<oedometer>;
using pebble::vec3;

/// The stamp: the cell's second disc (the base is the first).
constexpr pebble::wall_id<pebble::wall::disc> stamp{1};

/// The surface of the bed: the mean top of its highest 5 % of grains [m].
double surface(const cell_simulation& s) {
  std::vector<double> tops;
  for (const pebble::particle_id p : s.particles()) tops.push_back(s.position(p).z() + s.radius(p));
  const std::size_t highest = std::max<std::size_t>(1, tops.size() / 20);
  std::nth_element(tops.begin(), tops.begin() + highest, tops.end(), std::greater<>());
  double sum = 0;
  for (std::size_t k = 0; k < highest; ++k) sum += tops[k];
  return sum / static_cast<double>(highest);
}

/// What the phases found, for those after them and for the report (part of every checkpoint).
struct findings {
  double filled_at = 0;       ///< the pour's end [s]
  double top = 0;             ///< the highest grain's top after the pour [m]
  double seated = 0;          ///< the stamp's height once seated [m]
  double surface_before = 0;  ///< the bed's surface before loading [m]
  double loading_start = 0;   ///< [s]
  std::vector<double> peak, surface_after;  ///< per cycle: peak p, the surface after it

  /// An observer only so that it travels with every phase's checkpoints: it does nothing.
  void operator()(const cell_simulation&) const noexcept {}
  template <class Archive>
  void persist(Archive& a) {
    a(filled_at, top, seated, surface_before, loading_start, peak, surface_after);
  }
};

}  // namespace

int main(int argc, char** argv) {
  const examples::run_options opt =
      examples::parse_run_options(argc, argv, {1500, 0.5, "out/06_oedometer_cell"});
  std::filesystem::create_directories(opt.out);

  const double young = 4.62e6, density = 2650;
  pebble::materials mats;
  const auto sand = mats.add({.density = density, .young_modulus = young, .poisson_ratio = 0.17});
  const auto steel = mats.add({.density = 7800, .young_modulus = 2.1e11, .poisson_ratio = 0.3});
  mats.pair(sand, sand, {.restitution = 0.5, .friction = 0.3});
  mats.pair(sand, steel, {.restitution = 0.5, .friction = 0.3});

  // Grains on a jittered lattice inside the cell, poured by gravity; the cylinder is as tall as
  // the lattice so that none leaves while they fall.
  const double radius = 0.005, d_min = 0.19e-3, d_max = 0.5e-3, spacing = 1.1 * d_max;
  const int across = static_cast<int>(2 * (radius - d_max) / spacing);
  std::vector<vec3> sites;
  for (int layer = 0; static_cast<int>(sites.size()) < opt.particles; ++layer)
    for (int i = 0; i < across; ++i)
      for (int j = 0; j < across; ++j) {
        const vec3 x(-radius + d_max + (i + 0.5) * spacing, -radius + d_max + (j + 0.5) * spacing,
                     (layer + 0.5) * spacing);
        if (std::hypot(x.x(), x.y()) < radius - 0.6 * d_max &&
            static_cast<int>(sites.size()) < opt.particles)
          sites.push_back(x);
      }
  const double fill_height = sites.back().z() + spacing;

  // The stamp, a disc a hair narrower than the cell, waits above the lattice while the grains
  // are poured, so that the scene has the same walls in every phase (a checkpoint's rule).
  cell_simulation sim{mats};
  sim.gravity({0, 0, -9.81});
  sim.add_wall(pebble::wall::cylinder{.axis = {0, 0, 1}, .radius = radius, .length = fill_height},
               steel);
  sim.add_wall(pebble::wall::disc{.radius = radius}, steel);
  sim.add_wall(pebble::wall::disc{.centre = {0, 0, fill_height + d_max}, .radius = 0.999 * radius},
               steel);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> diameter(d_min, d_max),
      jitter(-0.02 * d_min, 0.02 * d_min);
  double grain_volume = 0;
  for (const vec3& x : sites) {
    const double d = diameter(rng);
    sim.add(pebble::shape::sphere{0.5 * d}, sand, x + vec3(jitter(rng), jitter(rng), 0));
    grain_volume += M_PI / 6 * d * d * d;
  }
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(0.1 * d_min);

  const double area = M_PI * radius * radius, weight = density * grain_volume * 9.81;
  const auto void_ratio = [&](double height) {
    return (area * height - grain_volume) / grain_volume;
  };
  const double u_max = 0.15e-3, cycle = 0.1;
  const auto cycles = static_cast<std::uint32_t>(std::max(1.0, std::round(opt.time / cycle)));
  findings found;
  found.peak.assign(cycles, 0.0);
  found.surface_after.assign(cycles, 0.0);

  // A phase runs unless the run resumes in a later one, and continues from its checkpoint if
  // the run resumes in it.
  const examples::checkpointing checkpoints = opt.checkpoints();
  const std::size_t resumed = examples::resume_phase(checkpoints, {"pour", "seat", "load"});
  const auto runs = [&](std::size_t phase) { return resumed == 3 || resumed <= phase; };
  const auto start = std::chrono::steady_clock::now();
  if (runs(0)) {
    // Pouring: until the grains have come to rest (kinetic energy per grain, looked at every
    // 10 ms, below that of a grain moving at 1 mm/s), at most 0.3 s (the paper fills for
    // 0.28 s).
    const double resting = 0.5 * density * grain_volume * 1e-6;
    const auto chunk = static_cast<std::uint64_t>(std::llround(0.01 / sim.time_step()));
    const auto at_rest = [&](const cell_simulation& s) {
      return s.steps() > 0 && s.steps() % chunk == 0 &&
             pebble::observe(s).kinetic_translational <= resting;
    };
    examples::run_phase(sim, checkpoints, "pour", resumed == 0, at_rest, [] { return 0.3; }, found);
    found.filled_at = sim.time();
    found.top = 0;
    for (const pebble::particle_id p : sim.particles())
      found.top = std::max(found.top, sim.position(p).z() + sim.radius(p));
  }
  if (runs(1)) {
    // Seating: the stamp comes down at 0.1 m/s to just above the highest grain, then at 5 mm/s
    // until it carries the grains' weight (a seated stamp, as in the test). Its velocity is
    // the wall's state, so a resumed run slows it down as the uninterrupted one did.
    sim.set_wall_velocity(stamp, {0, 0, -0.1});
    auto slow_down = pebble::every(sim.time_step(), [&](cell_simulation& s) {
      if (s.wall(stamp).centre.z() < found.top + 0.1 * d_min &&
          s.wall_velocity_at(stamp, s.wall(stamp).centre).z() < -5e-3)
        s.set_wall_velocity(stamp, {0, 0, -5e-3});
    });
    const auto carried = [&](const cell_simulation& s) {
      return s.wall_force(stamp).z() >= weight || s.wall(stamp).centre.z() <= 0;
    };
    // At most 1 s (the stamp meets the bed within milliseconds).
    examples::run_phase(
        sim, checkpoints, "seat", resumed == 1, carried, [&] { return found.filled_at + 1; }, found,
        slow_down);
    found.seated = sim.wall(stamp).centre.z();
    found.surface_before = surface(sim);
    found.loading_start = sim.time();
  }
  // Loading: the cycles, one run of them all.
  sim.set_wall_motion(stamp, {.shift = pebble::wall::along(
                                  {0, 0, -1}, pebble::wall::half_sine(u_max, cycle, cycles))});
  auto compression = pebble::every(
      1e-3,
      pebble::io::series_writer<cell_simulation>(
          opt.out / "compression.csv",
          {{"displacement_m",
            [&](const cell_simulation& s) { return found.seated - s.wall(stamp).centre.z(); }},
           {"relative_pressure",
            [&](const cell_simulation& s) { return s.wall_force(stamp).z() / area / young; }},
           {"void_ratio_under_stamp",
            [&](const cell_simulation& s) { return void_ratio(s.wall(stamp).centre.z()); }}}));
  auto load = pebble::io::wall_load_writer(opt.out / "stamp_load.csv", stamp, 1e-3);
  auto frames = pebble::every(0.02, pebble::io::vtk_writer{opt.out / "cell"});
  // Each cycle's peak pressure (sampled as the CSV is), and the bed's surface after it: at the
  // first step within half a step of the cycle's end.
  const auto cycle_of = [&](const cell_simulation& s) {
    return (s.time() - found.loading_start) / cycle;
  };
  auto peaks = pebble::every(1e-3, [&](const cell_simulation& s) {
    const auto k = std::min<std::size_t>(cycles - 1, static_cast<std::size_t>(cycle_of(s)));
    found.peak[k] = std::max(found.peak[k], s.wall_force(stamp).z() / area / young);
  });
  auto cycle_ends = pebble::every(sim.time_step(), [&](const cell_simulation& s) {
    const double half_step = 0.5 * s.time_step() / cycle;
    for (std::uint32_t k = 0; k < cycles; ++k)
      if (found.surface_after[k] == 0 && cycle_of(s) + half_step >= k + 1)
        found.surface_after[k] = surface(s);
  });
  examples::run_phase(
      sim, checkpoints, "load", resumed == 2, [](const cell_simulation&) { return false; },
      [&] { return found.loading_start + cycles * cycle; }, found, compression, load, frames, peaks,
      cycle_ends);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  int escaped = 0;
  for (const pebble::particle_id p : sim.particles()) {
    const vec3& x = sim.position(p);
    escaped += std::hypot(x.x(), x.y()) > radius || x.z() < 0 || x.z() > found.seated;
  }
  std::printf("pebble example 06: %zu sand grains in an oedometer cell, %u cycles of %.2f mm\n",
              sim.size(), cycles, 1e3 * u_max);
  std::printf(
      "  poured in %.3f s; stamp seated at %.3f mm, bed surface %.3f mm (void ratio %.3f)\n",
      found.filled_at, 1e3 * found.seated, 1e3 * found.surface_before,
      void_ratio(found.surface_before));
  for (std::uint32_t k = 0; k < cycles; ++k)
    std::printf("  cycle %u: peak p = P/E' %.3e; after it the surface %.4f mm, void ratio %.4f\n",
                k + 1, found.peak[k], 1e3 * found.surface_after[k],
                void_ratio(found.surface_after[k]));
  std::printf("  grains outside the cell                %d\n", escaped);
  std::printf("  wall time %.2f s, %.3g particle-steps/s, %llu steps\n", seconds,
              static_cast<double>(sim.size()) * static_cast<double>(sim.steps()) / seconds,
              static_cast<unsigned long long>(sim.steps()));
  std::printf("  wrote %s: cell.pvd (ParaView), compression.csv, stamp_load.csv\n",
              opt.out.string().c_str());
  return escaped == 0 ? 0 : 1;
}
