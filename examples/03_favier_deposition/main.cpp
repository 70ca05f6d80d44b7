// The deposition tests of Favier et al. (1999): multi-element axisymmetric particles dropped into
// a box. Three cases, each writing VTK frames, a side view (SVG) and a summary: the packing
// fraction of the settled bed and the distribution of the particles' axes (cos of the angle to
// the vertical; 0 lies flat, 1 stands up).
//   pair      200 two-element particles (10 mm spheres, aspect ratio 1.5)
//   cylinder  200 cylinders of aspect ratio 3 made of 20 inscribed elements (d = 6 mm)
//   taper     100 tapered particles (20 mm long, radius 5 to 2.5 mm) made of 12 elements
//
//   example_03_favier_deposition [--case pair|cylinder|taper|all] [--scale f] [--time s]
//                                [--out dir] [--checkpoint-minutes M] [--resume]
// Ctrl-C writes a checkpoint of the case running and ends; --resume reports the cases done from
// their last checkpoints and continues the interrupted one (common/checkpointed_run.hpp).
#include <pebble/clumps.hpp>
#include <pebble/shape/generate/profile.hpp>

#include <array>
#include <chrono>
#include <cmath>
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

using namespace pebble;
namespace gen = pebble::shape::generate;

struct favier : pebble::defaults {
  using shape = pebble::shape::axisymmetric_clump;
  using walls = pebble::walls<pebble::wall::plane>;
};

struct deposition_case {
  std::string name;
  shape::axisymmetric_clump particle;
  int count;
  double length;  // overall length [m]
  double width;   // largest diameter [m]
  gen::profile solid;
};

std::vector<deposition_case> cases() {
  const double d = 0.01;
  const gen::profile cylinder = gen::cylinder(0.006, 3), taper = gen::cone(0.02, 0.005, 0.0025);
  const gen::profile pair_outline{{{0, 0}, {0, 0}}};  // the two spheres are the solid
  return {{"pair", gen::pair("pair", d, 1.5), 200, 1.5 * d, d, pair_outline},
          {"cylinder", gen::inscribe("cylinder", cylinder, 20), 200, 0.018, 0.006, cylinder},
          {"taper", gen::inscribe("taper", taper, 12), 100, 0.02, 0.01, taper}};
}

struct summary {
  double packing_fraction = 0;
  std::array<int, 10> orientation{};  // histogram of |cos| to the vertical
  double order = 0;                   // mean of P2(cos) = (3 cos^2 - 1)/2
  double seconds = 0;
  double simulated = 0;
};

summary deposit(const deposition_case& c, double scale, double duration,
                const examples::checkpointing& checkpoints) {
  const std::filesystem::path& out = checkpoints.directory;
  materials mats;
  const auto glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  mats.pair(glass, glass, {.restitution = 0.5, .friction = 0.4});
  simulation<favier> sim(mats);
  const int count = std::max(10, static_cast<int>(std::lround(c.count * scale)));
  // A box three particle lengths wide; the particles start on a lattice three by three.
  const double spacing = 1.1 * c.length, box = 3 * spacing;
  const int per_row = 3;
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, glass);
  sim.add_wall(wall::plane{{0, 0, 0}, {1, 0, 0}}, glass);
  sim.add_wall(wall::plane{{box, 0, 0}, {-1, 0, 0}}, glass);
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 1, 0}}, glass);
  sim.add_wall(wall::plane{{0, box, 0}, {0, -1, 0}}, glass);
  std::mt19937 rng(1999);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < count; ++i) {
    const int layer = i / (per_row * per_row), k = i % (per_row * per_row);
    const vec3 x((k % per_row + 0.5) * spacing, (k / per_row + 0.5) * spacing,
                 (layer + 0.6) * spacing);
    vec3 axis(u(rng), u(rng), u(rng));
    if (axis.norm() < 1e-3) axis = vec3::UnitZ();
    sim.add(c.particle, glass, x, axis, vec3(0.2 * u(rng), 0.2 * u(rng), 0),
            vec3(5 * u(rng), 5 * u(rng), 5 * u(rng)));
  }
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(0.1 * c.width);
  const auto start = std::chrono::steady_clock::now();
  auto frames = every(0.05, io::vtk_writer{out / "deposit"});
  examples::run_checkpointed(sim, checkpoints, duration, frames);
  summary s;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  s.simulated = sim.time();

  // Packing fraction by sampling: the fraction of 20000 random points inside an element, in a
  // region a quarter length clear of the side walls, half a width above the floor and half a
  // length below the 80th percentile of the particle centres (statistical error about 0.004).
  std::vector<double> heights;
  for (std::uint32_t i = 0; i < sim.size(); ++i) {
    heights.push_back(sim.position({i}).z());
    const double cosine = std::abs(sim.orientation({i}).z());
    s.orientation[std::min(9, static_cast<int>(cosine * 10))] += 1;
    s.order += (1.5 * cosine * cosine - 0.5) / static_cast<double>(sim.size());
  }
  std::sort(heights.begin(), heights.end());
  const double margin = 0.25 * c.length, bottom = 0.5 * c.width,
               top = heights[heights.size() * 8 / 10] - 0.5 * c.length;
  const auto& ex = sim.bodies().element_positions();
  const auto& er = sim.bodies().element_radii();
  std::uniform_real_distribution<double> across(margin, box - margin),
      up(bottom, std::max(bottom, top));
  int inside = 0;
  const int samples = 20000;
  for (int k = 0; k < samples; ++k) {
    const vec3 p(across(rng), across(rng), up(rng));
    for (std::size_t e = 0; e < ex.size(); ++e)
      if ((ex[e] - p).squaredNorm() < er[e] * er[e]) {
        ++inside;
        break;
      }
  }
  s.packing_fraction = top > bottom ? static_cast<double>(inside) / samples : 0;
  examples::write_side_view(sim, box, heights.back() + c.length, out / "side_view.svg");
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::string which = "all";
  double scale = 1;
  const examples::run_options opt = examples::parse_run_options(
      argc, argv, {0, 1.5, "out/03_favier_deposition"},
      {{"--case", [&](const std::string& v) { which = v; }},
       {"--scale", [&](const std::string& v) { scale = std::atof(v.c_str()); }}});
  std::printf("pebble example 03: Favier et al. (1999) deposition of multi-element particles\n");
  for (const auto& c : cases()) {
    if (which != "all" && which != c.name) continue;
    examples::checkpointing checkpoints = opt.checkpoints();
    checkpoints.directory /= c.name;
    std::filesystem::create_directories(checkpoints.directory);
    const summary s = deposit(c, scale, opt.time, checkpoints);
    const auto& dir = checkpoints.directory;
    std::ofstream text(dir / "summary.txt");
    const auto both = [&](const char* format, auto... values) {
      std::printf(format, values...);
      char line[256];
      std::snprintf(line, sizeof line, format, values...);
      text << line;
    };
    both("%s: %zu elements, volume %.4g mm3 (exact union), %.2f s simulated in %.1f s\n",
         c.name.c_str(), c.particle.elements().size(), c.particle.volume() * 1e9, s.simulated,
         s.seconds);
    if (c.solid.points.size() > 2) {
      const auto f = gen::measure(c.particle, c.solid);
      both("  fidelity to the solid: volume %+.1f %%, surface deviation %.2f mm\n",
           100 * f.volume_error, f.surface_deviation * 1e3);
    }
    both("  packing fraction (core)     %.3f\n", s.packing_fraction);
    both("  orientation order P2        %+.3f (0 random, -0.5 all flat, 1 all upright)\n", s.order);
    both("  |cos(axis, vertical)|       ");
    for (int n : s.orientation) both("%4d", n);
    both("\n                               0.0 ... 1.0 in tenths\n");
  }
  std::printf("  wrote %s/<case>/deposit.pvd, side_view.svg, summary.txt\n",
              opt.out.string().c_str());
}
