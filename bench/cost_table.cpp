// Spheres against clumps at the same bulk volume of material (docs/benchmarks.md): the table
// the seed papers make. 2000 glass spheres of 10 mm, run without rolling resistance and with
// each rolling model; then the same solid volume as clumps of 2, 3, 5, 10 and 20 elements (a
// cylinder of aspect ratio 2 and diameter 10 mm inscribed with n spheres, Favier 1999), as
// axisymmetric clumps. Each bed is poured and settled once (cached), then run for 0.05 s
// simulated at dt = 0.2 T_R: bodies, elements, contacts, wall time, simulated s per wall s.
//
//   bench_cost_table
#include <pebble/clumps.hpp>
#include <pebble/shape/generate/profile.hpp>

#include <chrono>
#include <cstdio>
#include <string>
#include <support/shaped_bed.hpp>

namespace {

using namespace pebble;

constexpr double diameter = bench::bead_diameter, simulated = 0.05;
constexpr std::size_t spheres = 2000;

template <class Rolling, class Shape>
void row(const std::string& label, const std::string& cache, const Shape& s, std::size_t n,
         double spacing, std::size_t elements_per_body) {
  using config =
      test::bundle<contact::hertz_mindlin, Rolling, integrate::velocity_verlet, false, Shape>;
  const bench::bed_materials m;
  auto sim =
      bench::load_shaped<Shape, config>(bench::settled_shaped_bed(cache, s, n, spacing), s, m);
  sim.run(100 * sim.time_step());
  const auto start = std::chrono::steady_clock::now();
  sim.run(simulated);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const observables o = observe(sim);
  const double body_steps = static_cast<double>(sim.size()) * simulated / sim.time_step();
  std::printf("| %s | %zu | %zu | %zu | %.2f | %.3f | %.0f |\n", label.c_str(), sim.size(),
              sim.size() * elements_per_body, o.particle_contacts + o.wall_contacts, wall,
              simulated / wall, wall / body_steps * 1e9);
  std::fflush(stdout);
}

}  // namespace

int main() {
  const double volume = static_cast<double>(spheres) * M_PI / 6 * diameter * diameter * diameter;
  std::printf(
      "| bodies | N | elements | contacts | wall time for %.2f s [s] | simulated s per "
      "wall s | ns per body-step |\n|---|---|---|---|---|---|---|\n",
      simulated);
  const shape::sphere sphere{diameter / 2};
  const double sphere_spacing = 1.1 * diameter;
  row<rolling::none>("spheres, no rolling resistance", "cost_sphere", sphere, spheres,
                     sphere_spacing, 1);
  row<rolling::constant_torque>("spheres, constant_torque", "cost_sphere", sphere, spheres,
                                sphere_spacing, 1);
  row<rolling::rvd>("spheres, rvd", "cost_sphere", sphere, spheres, sphere_spacing, 1);
  row<rolling::viscous>("spheres, viscous", "cost_sphere", sphere, spheres, sphere_spacing, 1);
  const shape::generate::profile cylinder = shape::generate::cylinder(diameter, 2);
  for (int n : {2, 3, 5, 10, 20}) {
    const shape::axisymmetric_clump c =
        shape::generate::inscribe("cylinder-" + std::to_string(n), cylinder, n);
    const auto bodies = static_cast<std::size_t>(std::lround(volume / c.volume()));
    row<rolling::none>(std::to_string(n) + "-element clumps", "cost_cylinder_" + std::to_string(n),
                       c, bodies, 2.3 * diameter, static_cast<std::size_t>(n));
  }
}
