// The deposition examples of Favier et al. (1999), Figure 5, as a study: multi-element particles
// placed at random in a box without overlapping, then settled under gravity.
//   pair      200 two-element particles (10 mm spheres, aspect ratio 1.5)
//   cylinder  200 cylinders of aspect ratio 3 (d = 6 mm) made of 20 inscribed elements
//   taper     100 tapered particles (20 mm long, radius 5 to 2.5 mm) made of 12 elements
// each as axisymmetric clumps (the axis only, Favier's scheme) and as general clumps (a
// quaternion), each with the exact union's mass and inertia and with Favier's summed spheres
// (eqs. 9-11, overlaps counted twice), over several random seeds. Per run: the solid fraction of
// the bed's core, the orientation of the axes, the stepping time per particle-step; the paper
// shows pictures only, so the study reports what its Figure 5 shows as numbers
// (docs/studies/favier_deposition.md).
//
//   study_favier_deposition [--set pair|cylinder|taper|all] [--bodies axisymmetric|general|both]
//                           [--mass exact|favier|both] [--seeds N] [--first-seed K]
//                           [--scale f] [--time s] [--at-rest m/s] [--check] [--out dir]
//                           [--checkpoint-minutes M] [--resume]
// Writes <out>/<set>/<bodies>-<mass>-seed<K>/ (deposit.pvd frames, settling.csv, side_view.svg,
// result.csv), <out>/results.csv (a row per run) and <out>/shapes.csv (the shapes' volumes and
// inertias under both mass models). --resume keeps the finished runs, continues the
// interrupted one from its checkpoint and runs the rest. --check ends with exit code 1 if a run
// did not settle or its bed is out of the loose range the test suite accepts.
#include <pebble/clumps.hpp>
#include <pebble/insert/fill.hpp>
#include <pebble/io/series_writer.hpp>
#include <pebble/shape/generate/profile.hpp>
#include <pebble/shape/summed_spheres.hpp>

#include <algorithm>
#include <bed_measures.hpp>
#include <cmath>
#include <common/checkpointed_run.hpp>
#include <common/run_options.hpp>
#include <common/side_view.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <optional>
#include <results.hpp>
#include <shared/choices.hpp>
#include <shared/csv_rows.hpp>
#include <shared/stepping_clock.hpp>
#include <string>
#include <vector>

namespace {

using namespace pebble;
namespace gen = pebble::shape::generate;

template <class Shape>
struct deposition : pebble::defaults {
  using shape = Shape;
  using walls = pebble::walls<pebble::wall::plane>;
};

struct particle_set {
  std::string name;
  int count;
  std::vector<shape::axial_element> elements;  ///< in order along the axis
  double length, width;                        ///< overall [m]
  std::optional<gen::profile> solid;           ///< the solid inscribed (the pair is its spheres)
  /// Volume of the union [m^3]: the particle's space in the box under either mass model.
  double volume() const { return shape::axisymmetric_clump(name, elements).volume(); }
};

/// The elements of a generated clump at the offsets it was generated with (along its solid).
std::vector<shape::axial_element> as_generated(const shape::axisymmetric_clump& c) {
  std::vector<shape::axial_element> e = c.elements();
  for (auto& element : e) element.offset += c.centroid_offset();
  return e;
}

std::vector<particle_set> particle_sets() {
  const gen::profile cylinder = gen::cylinder(0.006, 3), taper = gen::cone(0.02, 0.005, 0.0025);
  return {{"pair", 200, as_generated(gen::pair("pair", 0.01, 1.5)), 0.015, 0.01, std::nullopt},
          {"cylinder", 200, as_generated(gen::inscribe("cylinder", cylinder, 20)), 0.018, 0.006,
           cylinder},
          {"taper", 100, as_generated(gen::inscribe("taper", taper, 12)), 0.02, 0.01, taper}};
}

bool favier_mass(const std::string& mass) {
  return mass == "favier";
}

shape::axisymmetric_clump axisymmetric_shape(const particle_set& set, const std::string& mass) {
  using model = shape::axisymmetric_clump::mass_model;
  return {set.name, set.elements, favier_mass(mass) ? model::sum_of_spheres : model::exact_union};
}

shape::clump general_shape(const particle_set& set, const std::string& mass) {
  std::vector<shape::element> on_axis;
  for (const auto& e : set.elements) on_axis.push_back({{0, 0, e.offset}, e.radius});
  return favier_mass(mass) ? shape::clump(set.name, on_axis, shape::summed_spheres(on_axis))
                           : shape::clump(set.name, on_axis);
}

/// sqrt(2 E_kinetic / M), translation and rotation: the bed's speed scale [m/s].
template <class Simulation>
double speed_scale(const Simulation& sim) {
  const auto& b = sim.bodies();
  double energy = 0, mass = 0;
  for (std::uint32_t i = 0; i < b.size(); ++i) {
    energy += 0.5 * b.mass(i) * b.velocity[i].squaredNorm() + b.rotational_energy(i);
    mass += b.mass(i);
  }
  return std::sqrt(2 * energy / mass);
}

struct run_plan {
  double scale;    ///< of the paper's particle counts
  double longest;  ///< simulated time allowed to settle [s]
  double at_rest;  ///< speed scale below which the bed is settled [m/s]
};

template <class Shape>
study::run_result deposit(const particle_set& set, const Shape& particle, const std::string& bodies,
                          const std::string& mass, int seed, const run_plan& plan,
                          const examples::checkpointing& c) {
  materials mats;
  const auto glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  mats.pair(glass, glass, {.restitution = 0.5, .friction = 0.4});
  using scene = simulation<deposition<Shape>>;
  scene sim(mats);
  sim.threads(1);  // the cost per particle-step is that of one core
  const int count = std::max(10, static_cast<int>(std::lround(set.count * plan.scale)));
  // The paper gives no box: three particle lengths and a tenth wide, the floor at z = 0.
  const double box = 3.3 * set.length;
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, glass);
  sim.add_wall(wall::plane{{0, 0, 0}, {1, 0, 0}}, glass);
  sim.add_wall(wall::plane{{box, 0, 0}, {-1, 0, 0}}, glass);
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 1, 0}}, glass);
  sim.add_wall(wall::plane{{0, box, 0}, {0, -1, 0}}, glass);
  // "Randomly positioned in the box without overlapping": uniform places and directions in a
  // column that holds them at a solid fraction of 0.15, at rest (the union's volume, so that
  // both mass models start from the same column).
  const double fill_height = count * set.volume() / (0.15 * box * box);
  insert::random_stream random(static_cast<std::uint64_t>(seed));
  const insert::clump_sizes<Shape> sizes{
      particle,
      insert::size_distribution::single(std::cbrt(6 * particle.volume() / std::numbers::pi))};
  const auto filled = insert::fill(sim, insert::box_region{{0, 0, 0}, {box, box, fill_height}},
                                   sizes, glass, insert::fill_target::count(count), random);
  if (!filled.complete) {
    std::fprintf(stderr, "%s: only %zu of %d particles found a free place\n",
                 c.directory.string().c_str(), filled.placed, count);
    std::exit(1);
  }
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(0.1 * set.width);

  study::stepping_clock clock;
  auto frames = every(0.05, io::vtk_writer{c.directory / "deposit"});
  auto settling = every(0.01, io::series_writer<scene>{
                                  c.directory / "settling.csv",
                                  {{"speed_scale", [](const scene& s) { return speed_scale(s); }},
                                   {"contacts", [](const scene& s) {
                                      return static_cast<double>(observe(s).particle_contacts);
                                    }}}});
  // Settled once the speed scale is below plan.at_rest after the fall (checked every 100 steps).
  const double fall = std::sqrt(2 * fill_height / 9.81);
  const auto settled = [&](const scene& s) {
    return s.time() > fall && s.steps() % 100 == 0 && speed_scale(s) < plan.at_rest;
  };
  examples::run_phase(
      sim, c, "checkpoint", examples::resume_phase(c, {"checkpoint"}) == 0, settled,
      [&] { return plan.longest; }, clock, frames, settling);

  study::run_result r;
  r.set = set.name;
  r.bodies = bodies;
  r.mass = mass;
  r.seed = seed;
  r.particles = static_cast<int>(sim.size());
  r.elements = static_cast<int>(particle.elements().size());
  r.simulated = sim.time();
  r.settled = speed_scale(sim) < plan.at_rest ? 1 : 0;
  r.steps = clock.steps();
  r.wall = clock.seconds();
  // The core: half a length clear of the side walls, half a width clear of the floor and under
  // the 80th percentile of the centres; sampled on a grid of a thirtieth of the width.
  const auto core = study::bed_core(sim, box, 0.5 * set.length, 0.5 * set.width, 0.5 * set.width);
  r.core_height = core.high.z() - core.low.z();
  r.packing =
      r.core_height > 0 ? solid_fraction_by_points(sim, core, set.width / 30).fraction() : 0;
  const auto order = study::order_of(study::body_axes(sim));
  r.p2 = order.p2;
  r.s = order.s;
  r.histogram = order.histogram;
  double top = 0;
  for (const auto p : sim.particles()) top = std::max(top, sim.position(p).z());
  examples::write_side_view(sim, box, top + set.length, c.directory / "side_view.svg");
  study::write_csv(c.directory / "result.csv", study::run_result::header(), {r.row()});
  return r;
}

/// The loose outcome the test suite accepts: settled, a bed with a core, a solid fraction of a
/// random packing of such grains (0.35 to 0.75), and the long particles (the cylinders and the
/// tapers, aspect ratios 3 and 2) lying flatter than an isotropic set (P2 < 0).
bool plausible(const study::run_result& r) {
  const bool flat = r.set == "pair" || r.p2 < 0;
  const bool ok =
      r.settled == 1 && r.core_height > 0 && r.packing > 0.35 && r.packing < 0.75 && flat;
  if (!ok)
    std::fprintf(stderr,
                 "check failed: %s %s %s seed %d: settled %d, core %.4f m, packing %.3f, "
                 "P2 %+.3f\n",
                 r.set.c_str(), r.bodies.c_str(), r.mass.c_str(), r.seed, r.settled, r.core_height,
                 r.packing, r.p2);
  return ok;
}

/// Volume and inertia of each set's particle under both mass models, and how well the elements
/// fill the solid they are inscribed in.
void write_shapes(const std::vector<particle_set>& sets, const std::filesystem::path& file) {
  std::vector<std::string> rows;
  for (const auto& set : sets) {
    const auto exact = axisymmetric_shape(set, "exact"), summed = axisymmetric_shape(set, "favier");
    const auto fit = set.solid ? gen::measure(exact, *set.solid) : gen::fidelity{0, 0};
    char row[256];
    std::snprintf(row, sizeof row, "%s,%zu,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.4f,%.4f",
                  set.name.c_str(), exact.elements().size(), exact.volume(), summed.volume(),
                  exact.axial_inertia(), summed.axial_inertia(), exact.transverse_inertia(),
                  summed.transverse_inertia(), fit.volume_error, fit.surface_deviation);
    rows.push_back(row);
  }
  study::write_csv(file,
                   "set,elements,volume_exact_m3,volume_summed_m3,axial_exact_m5,axial_summed_m5,"
                   "transverse_exact_m5,transverse_summed_m5,volume_error_vs_solid,"
                   "surface_deviation_m",
                   rows);
}

}  // namespace

int main(int argc, char** argv) {
  std::string set_choice = "all", bodies_choice = "both", mass_choice = "both";
  int seeds = 3, first_seed = 1;
  bool check = false;
  run_plan plan{1, 4, 0.005};
  const auto option_int = [](int& target, int low) {
    return [&target, low](const std::string& v) {
      target = std::atoi(v.c_str());
      if (target < low) {
        std::fprintf(stderr, "option value %s; allowed range [%d, inf)\n", v.c_str(), low);
        std::exit(2);
      }
    };
  };
  examples::run_options opt = examples::parse_run_options(
      argc, argv, {0, plan.longest, "out/studies/favier_deposition"},
      {{"--set", [&](const std::string& v) { set_choice = v; }},
       {"--bodies", [&](const std::string& v) { bodies_choice = v; }},
       {"--mass", [&](const std::string& v) { mass_choice = v; }},
       {"--seeds", option_int(seeds, 1)},
       {"--first-seed", option_int(first_seed, 0)},
       {"--scale", [&](const std::string& v) { plan.scale = std::atof(v.c_str()); }},
       {"--at-rest", [&](const std::string& v) { plan.at_rest = std::atof(v.c_str()); }}},
      {{"--check", [&] { check = true; }}});
  plan.longest = opt.time;
  std::printf("pebble study: Favier et al. (1999) deposition of multi-element particles\n");
  std::filesystem::create_directories(opt.out);
  const auto sets = particle_sets();
  write_shapes(sets, opt.out / "shapes.csv");

  std::vector<study::run_result> runs;
  bool all_plausible = true;
  for (const auto& set : sets) {
    const auto chosen = study::choices("--set", set_choice, {"pair", "cylinder", "taper"});
    if (std::find(chosen.begin(), chosen.end(), set.name) == chosen.end()) continue;
    // Seeds outermost, so that the variants' runs interleave and their costs compare on a
    // shared machine.
    for (int seed = first_seed; seed < first_seed + seeds; ++seed)
      for (const auto& bodies :
           study::choices("--bodies", bodies_choice, {"axisymmetric", "general"}))
        for (const auto& mass : study::choices("--mass", mass_choice, {"exact", "favier"})) {
          examples::checkpointing c = opt.checkpoints();
          c.directory /= set.name + "/" + bodies + "-" + mass + "-seed" + std::to_string(seed);
          std::filesystem::create_directories(c.directory);
          const auto done = study::csv_rows(c.directory / "result.csv");
          study::run_result r;
          if (opt.resume && done.size() == 1)
            r = study::run_result::parse(done.front());
          else if (bodies == "axisymmetric")
            r = deposit(set, axisymmetric_shape(set, mass), bodies, mass, seed, plan, c);
          else
            r = deposit(set, general_shape(set, mass), bodies, mass, seed, plan, c);
          std::printf(
              "  %-8s %-18s %-6s seed %d: phi %.3f  P2 %+.3f  S %.3f  %.2f s simulated, "
              "%.2f us per particle-step%s\n",
              set.name.c_str(), r.bodies.c_str(), mass.c_str(), seed, r.packing, r.p2, r.s,
              r.simulated, r.microseconds_per_particle_step(), r.settled ? "" : "  (not settled)");
          std::fflush(stdout);
          all_plausible = plausible(r) && all_plausible;
          runs.push_back(r);
        }
  }
  std::vector<std::string> rows;
  for (const auto& r : runs) rows.push_back(r.row());
  study::write_csv(opt.out / "results.csv", study::run_result::header(), rows);

  std::printf(
      "\nmeans over seeds (+- sample standard deviation), median stepping time per "
      "particle-step:\n");
  const auto phi = study::over_seeds(runs, [](const auto& r) { return r.packing; });
  const auto p2 = study::over_seeds(runs, [](const auto& r) { return r.p2; });
  const auto cost =
      study::over_seeds(runs, [](const auto& r) { return r.microseconds_per_particle_step(); });
  for (const auto& [key, m] : phi) {
    const auto& [set, bodies, mass] = key;
    std::printf(
        "  %-8s %-18s %-6s phi %.3f +- %.3f   P2 %+.3f +- %.3f   median %.2f us (n = %zu)\n",
        set.c_str(), bodies.c_str(), mass.c_str(), m.mean, m.deviation, p2.at(key).mean,
        p2.at(key).deviation, cost.at(key).median, m.n);
  }
  std::printf("wrote %s/results.csv, shapes.csv and <set>/<run>/\n", opt.out.string().c_str());
  return check && !all_plausible ? 1 : 0;
}
