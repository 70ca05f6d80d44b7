// Spheres against multi-spheres under cyclic oedometric compression (the oedometer paper in the
// seed studies, EDEM): a steel cylinder D = 10 mm on a fixed base, filled with Klaipeda sand to
// H = 5 mm (grains.hpp), then a stamp driven along half sine waves of U_max = 0.15 mm and 0.1 s,
// or held by a servo to half sine waves of pressure. Per run: the initial void ratio (the
// paper's e0 = V_cylinder / V_grains - 1), the pressure and void ratio through the cycles, the
// constrained modulus of each cycle (cycles.hpp), the densification, the cost
// (docs/studies/oedometer.md).
//
//   study_oedometer [--grains spheres|clumps|both] [--control displacement|servo|both]
//                   [--diameter m] [--height m] [--cycles N] [--period s] [--seeds N]
//                   [--first-seed K]
//                   [--servo-pressure Pa] [--threads N] [--check] [--out dir]
//                   [--checkpoint-minutes M] [--resume]
// Writes <out>/<grains>-<control>-seed<K>/ (compression.csv, cell.pvd, result.csv),
// <out>/results.csv, <out>/cycles.csv and <out>/grains.csv (the twelve shapes). Each run has three
// phases, pour (then the grains above H are struck off), seat and load, checkpointed as
// common/checkpointed_run.hpp says;
// --resume keeps the finished runs and continues the interrupted one. The servo's pressure
// amplitude is the first cycle's peak of the displacement run of the same grains and seed,
// unless --servo-pressure gives it.
#include <pebble/clumps.hpp>
#include <pebble/pebble.hpp>
#include <pebble/shape/generate/equal_spheres.hpp>

#include <cmath>
#include <common/checkpointed_run.hpp>
#include <common/run_options.hpp>
#include <cstdio>
#include <cstdlib>
#include <cycles.hpp>
#include <filesystem>
#include <grains.hpp>
#include <map>
#include <numbers>
#include <oedometer_results.hpp>
#include <shared/choices.hpp>
#include <shared/csv_rows.hpp>
#include <shared/stepping_clock.hpp>
#include <string>
#include <vector>

namespace {

using namespace pebble;

template <class Shape>
struct oedometer : pebble::defaults {
  using contact = pebble::contact::hertz_mindlin;
  using shape = Shape;
  using walls = pebble::walls<pebble::wall::cylinder, pebble::wall::disc>;
};

/// The stamp: the cell's second disc (the base is the first).
constexpr wall_id<wall::disc> stamp{1};

struct cell_plan {
  double radius = 0.005, height = 0.005;  ///< the cell [m]
  double amplitude = 0.15e-3;             ///< U_max [m]
  double period = 0.1;                    ///< of a cycle [s]
  int cycles = 5;
  unsigned threads = 1;
  double area() const { return std::numbers::pi * radius * radius; }
};

/// What the phases found, carried by every checkpoint (an observer that does nothing else).
struct findings {
  double grain_volume = 0;                   ///< of the grains left after the strike-off [m^3]
  double grains = 0;                         ///< their number
  double seated = 0;                         ///< the stamp's height once seated [m]
  double seat_force = 0;                     ///< [N]
  double loading_start = 0;                  ///< [s]
  std::vector<study::stamp_sample> samples;  ///< of the loading

  template <class Simulation>
  void operator()(const Simulation&) const noexcept {}
  template <class Archive>
  void persist(Archive& a) {
    a(grain_volume, grains, seated, seat_force, loading_start, samples);
  }
};

template <class Simulation>
double highest_top(const Simulation& sim) {
  double top = 0;
  const auto& b = sim.bodies();
  for (std::size_t e = 0; e < b.element_positions().size(); ++e)
    top = std::max(top, b.element_positions()[e].z() + b.element_radii()[e]);
  return top;
}

template <class Shape>
study::oedometer_result run_cell(const std::string& grains, const std::string& control, int seed,
                                 double servo_pressure, const cell_plan& plan,
                                 const examples::checkpointing& c) {
  using cell = simulation<oedometer<Shape>>;
  const study::sand_material sand_data;
  materials mats;
  const auto sand = mats.add({.density = sand_data.density,
                              .young_modulus = sand_data.young,
                              .poisson_ratio = sand_data.poisson});
  const auto steel = mats.add({.density = 7800, .young_modulus = 2.1e11, .poisson_ratio = 0.3});
  const pair_parameters contact{.restitution = sand_data.restitution,
                                .friction = sand_data.friction};
  mats.pair(sand, sand, contact);
  mats.pair(sand, steel, contact);

  // The grains fall from a cloud at a solid fraction of 0.15, holding a twelfth more than a bed
  // of H at 0.62 would; the cylinder reaches above the cloud, and the stamp waits above it so
  // that every phase has the same walls (a checkpoint's rule).
  const double bed_volume = 0.62 * plan.area() * plan.height * 13 / 12;
  const double cloud = bed_volume / (0.15 * plan.area());
  const double largest = std::max(study::sphere_sizes().largest, study::clump_sizes().largest);
  cell sim(mats);
  sim.threads(plan.threads);
  sim.gravity({0, 0, -9.81});
  sim.add_wall(
      wall::cylinder{.axis = {0, 0, 1}, .radius = plan.radius, .length = cloud + 2 * largest},
      steel);
  sim.add_wall(wall::disc{.radius = plan.radius}, steel);
  sim.add_wall(wall::disc{.centre = {0, 0, cloud + largest}, .radius = 0.999 * plan.radius}, steel);
  insert::random_stream random(static_cast<std::uint64_t>(seed));
  const auto filled =
      study::fill_grains(sim, insert::cylinder_region{{0, 0, 0}, {0, 0, 1}, plan.radius, cloud},
                         sand, sand_data.density, bed_volume, random);
  if (!filled.complete) {
    std::fprintf(stderr, "%s: the cloud took only %zu grains\n", c.directory.string().c_str(),
                 filled.placed);
    std::exit(1);
  }
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(0.1 * study::clump_sizes().smallest);

  findings found;
  study::stepping_clock clock;  // in every phase's checkpoints: wall time over interruptions
  const std::size_t resumed = examples::resume_phase(c, {"pour", "seat", "load"});
  const auto runs = [&](std::size_t phase) { return resumed == 3 || resumed <= phase; };
  if (runs(0)) {
    // Pouring until the grains rest (kinetic energy below that of all of them at 1 mm/s,
    // looked at every 10 ms), at most 0.3 s (the paper fills for 0.28 s); then the grains
    // whose centres are above H are struck off: the paper stops its filling when the bed
    // reaches the cell's volume and counts e0 = V_cylinder / V_grains - 1 as if the bed's
    // surface were at H. (Striking off every grain reaching above H leaves a gap under H that
    // the cylinder's volume counts as void.)
    const auto chunk = static_cast<std::uint64_t>(std::llround(0.01 / sim.time_step()));
    const auto at_rest = [&](const cell& s) {
      if (s.steps() == 0 || s.steps() % chunk != 0) return false;
      double mass = 0;
      for (const auto p : s.particles()) mass += s.mass(p);
      return observe(s).kinetic_translational <= 0.5 * mass * 1e-6;
    };
    examples::run_phase(
        sim, c, "pour", resumed == 0, at_rest, [] { return 0.3; }, found, clock);
    sim.remove_particles(
        [&](const cell& s, particle_id p) { return s.position(p).z() > plan.height; });
    for (const auto p : sim.particles()) found.grain_volume += body_volume(sim, p);
    found.grains = static_cast<double>(sim.size());
  }
  if (runs(1)) {
    // Seating: the stamp comes down at 1 m/s through the empty cloud's height to just above
    // the highest grain, then at 5 mm/s until it carries the grains' weight.
    const double top = highest_top(sim), weight = sand_data.density * found.grain_volume * 9.81;
    sim.set_wall_velocity(stamp, {0, 0, -1});
    auto slow_down = every(sim.time_step(), [&](cell& s) {
      if (s.wall(stamp).centre.z() < top + 0.2 * study::clump_sizes().smallest &&
          s.wall_velocity_at(stamp, s.wall(stamp).centre).z() < -5e-3)
        s.set_wall_velocity(stamp, {0, 0, -5e-3});
    });
    const auto carried = [&](const cell& s) {
      return s.wall_force(stamp).z() >= weight || s.wall(stamp).centre.z() <= 0;
    };
    examples::run_phase(
        sim, c, "seat", resumed == 1, carried, [&] { return sim.time() + 1; }, found, clock,
        slow_down);
    found.seated = sim.wall(stamp).centre.z();
    found.seat_force = sim.wall_force(stamp).z();
    found.loading_start = sim.time();
  }

  // Loading: the cycles, displacement-driven or servo-held.
  const double start = found.loading_start, area = plan.area();
  const int cycles = plan.cycles;
  if (control == "displacement")
    sim.set_wall_motion(
        stamp,
        {.shift = wall::along({0, 0, -1}, wall::half_sine(plan.amplitude, plan.period,
                                                          static_cast<std::uint32_t>(cycles)))});
  // The servo's target force rises from the seating force along |sin(pi t / T)| to the
  // amplitude's, each cycle, and stays at the seating force after the last. Gain: a force
  // error of 5 % of the peak drives the stamp at the displacement drive's peak speed,
  // pi U_max / T (wall/servo.hpp bounds it; the run's tracking error is reported).
  const double peak_speed = std::numbers::pi * plan.amplitude / plan.period;
  const auto target_at = [&](double t) {
    const double into = t - start;
    const double rise = into < cycles * plan.period
                            ? std::abs(std::sin(std::numbers::pi * into / plan.period))
                            : 0.0;
    return found.seat_force + (servo_pressure * area - found.seat_force) * rise;
  };
  if (control == "servo")
    sim.set_wall_servo(stamp, {.target_force = target_at(sim.time()),
                               .gain = peak_speed / (0.05 * servo_pressure * area),
                               .max_speed = 4 * peak_speed});
  auto target = every(sim.time_step(), [&](cell& s) {
    if (control == "servo") s.set_wall_servo_target(stamp, target_at(s.time()));
  });
  auto record = every(2.5e-4, [&](const cell& s) {
    found.samples.push_back({s.time(), s.wall(stamp).centre.z(), s.wall_force(stamp).z() / area});
  });
  auto compression = every(
      1e-3, io::series_writer<cell>(
                c.directory / "compression.csv",
                {{"displacement_m",
                  [&](const cell& s) { return found.seated - s.wall(stamp).centre.z(); }},
                 {"pressure_pa", [&](const cell& s) { return s.wall_force(stamp).z() / area; }},
                 {"relative_pressure",
                  [&](const cell& s) { return s.wall_force(stamp).z() / area / sand_data.young; }},
                 {"void_ratio_under_stamp", [&](const cell& s) {
                    return area * s.wall(stamp).centre.z() / found.grain_volume - 1;
                  }}}));
  auto frames = every(0.02, io::vtk_writer{c.directory / "cell"});
  examples::run_phase(
      sim, c, "load", resumed == 2, [](const cell&) { return false; },
      [&] { return start + cycles * plan.period; }, found, clock, target, record, compression,
      frames);

  study::oedometer_result r;
  r.grains = grains;
  r.control = control;
  r.seed = seed;
  r.particles = static_cast<int>(found.grains);
  r.elements = static_cast<int>(sim.bodies().element_positions().size());
  r.initial_void_ratio = area * plan.height / found.grain_volume - 1;
  r.seated_void_ratio = area * found.seated / found.grain_volume - 1;
  r.steps = static_cast<double>(sim.steps());
  r.time_step = sim.time_step();
  r.wall = clock.seconds();
  r.cycles =
      study::analyse_cycles(found.samples, start, plan.period, cycles, area, found.grain_volume);
  if (control == "servo") {
    double sum = 0;
    for (const auto& sample : found.samples)
      sum += std::pow(sample.pressure * area - target_at(sample.time), 2);
    r.servo_error =
        std::sqrt(sum / static_cast<double>(found.samples.size())) / (servo_pressure * area);
  }
  int escaped = 0;
  for (const auto p : sim.particles()) {
    const vec3& x = sim.position(p);
    escaped +=
        std::hypot(x.x(), x.y()) > plan.radius || x.z() < 0 || x.z() > sim.wall(stamp).centre.z();
  }
  r.escaped = escaped;
  r.write(c.directory);
  return r;
}

/// The twelve multi-sphere grains: elements, aspect ratio (as the paper measures it, d_max /
/// d_min), sphericity.
void write_grain_shapes(const std::filesystem::path& file) {
  std::vector<std::string> rows;
  for (const auto& g : study::twelve_grains()) {
    const auto va = shape::generate::measure_union(g.elements());
    char row[160];
    std::snprintf(row, sizeof row, "%s,%zu,%.4f,%.4f", g.type_name().c_str(), g.elements().size(),
                  shape::generate::aspect_ratio(g),
                  shape::generate::sphericity(va.volume, va.area));
    rows.push_back(row);
  }
  study::write_csv(file, "grain,elements,aspect_ratio,sphericity", rows);
}

}  // namespace

int main(int argc, char** argv) {
  std::string grains_choice = "both", control_choice = "displacement";
  int seeds = 1, first_seed = 1;
  double servo_pressure = 0;
  bool check = false;
  cell_plan plan;
  const examples::run_options opt = examples::parse_run_options(
      argc, argv, {0, 0, "out/studies/oedometer"},
      {{"--grains", [&](const std::string& v) { grains_choice = v; }},
       {"--control", [&](const std::string& v) { control_choice = v; }},
       {"--diameter", [&](const std::string& v) { plan.radius = 0.5 * std::atof(v.c_str()); }},
       {"--height", [&](const std::string& v) { plan.height = std::atof(v.c_str()); }},
       {"--cycles", [&](const std::string& v) { plan.cycles = std::atoi(v.c_str()); }},
       {"--period", [&](const std::string& v) { plan.period = std::atof(v.c_str()); }},
       {"--seeds", [&](const std::string& v) { seeds = std::atoi(v.c_str()); }},
       {"--first-seed", [&](const std::string& v) { first_seed = std::atoi(v.c_str()); }},
       {"--servo-pressure", [&](const std::string& v) { servo_pressure = std::atof(v.c_str()); }},
       {"--threads",
        [&](const std::string& v) { plan.threads = static_cast<unsigned>(std::atoi(v.c_str())); }}},
      {{"--check", [&] { check = true; }}});
  if (plan.radius <= 0 || plan.height <= 0 || plan.period <= 0 || plan.cycles < 1 || seeds < 1 ||
      plan.threads < 1) {
    std::fprintf(stderr,
                 "--diameter, --height and --period must be in (0, inf), --cycles, --seeds and "
                 "--threads in [1, inf)\n");
    return 2;
  }
  std::printf("pebble study: spheres against multi-spheres under cyclic oedometric compression\n");
  std::filesystem::create_directories(opt.out);
  write_grain_shapes(opt.out / "grains.csv");
  std::vector<study::oedometer_result> runs;
  bool plausible = true;
  for (int seed = first_seed; seed < first_seed + seeds; ++seed)
    for (const auto& grains : study::choices("--grains", grains_choice, {"spheres", "clumps"})) {
      std::map<std::string, double> first_peak;
      for (const auto& control :
           study::choices("--control", control_choice, {"displacement", "servo"})) {
        examples::checkpointing c = opt.checkpoints();
        c.directory /= grains + "-" + control + "-seed" + std::to_string(seed);
        std::filesystem::create_directories(c.directory);
        double amplitude = servo_pressure;
        if (control == "servo" && amplitude <= 0) {
          if (!first_peak.count(grains)) {
            std::fprintf(stderr, "servo runs need --servo-pressure or a displacement run first\n");
            return 2;
          }
          amplitude = first_peak[grains];
        }
        study::oedometer_result r;
        if (opt.resume && study::oedometer_result::written(c.directory))
          r = study::oedometer_result::read(c.directory);
        else if (grains == "spheres")
          r = run_cell<shape::sphere>(grains, control, seed, amplitude, plan, c);
        else
          r = run_cell<shape::clump>(grains, control, seed, amplitude, plan, c);
        if (control == "displacement" && !r.cycles.empty())
          first_peak[grains] = r.cycles.front().peak_pressure;
        std::printf(
            "  %-7s %-12s seed %d: %d grains, e0 %.3f, seated e %.3f, %.0f s wall, "
            "%.3g particle-steps/s%s\n",
            grains.c_str(), control.c_str(), seed, r.particles, r.initial_void_ratio,
            r.seated_void_ratio, r.wall, r.particle_steps_per_second(),
            control == "servo" ? (", servo error " + std::to_string(r.servo_error)).c_str() : "");
        for (std::size_t k = 0; k < r.cycles.size(); ++k) {
          const auto& cy = r.cycles[k];
          std::printf(
              "    cycle %zu: e_i0 %.4f  peak p/E' %.3e  strain %.4f  M_load/E' %.4f  "
              "M_unload/E' %.4f\n",
              k + 1, cy.contact_void_ratio, cy.peak_pressure / study::sand_material{}.young,
              cy.peak_strain, cy.loading_modulus / study::sand_material{}.young,
              cy.unloading_modulus / study::sand_material{}.young);
        }
        std::fflush(stdout);
        plausible = study::plausible(r) && plausible;
        runs.push_back(r);
      }
    }
  study::write_results(opt.out, runs);
  study::print_ratios(runs);
  std::printf("wrote %s/results.csv, cycles.csv and <run>/\n", opt.out.string().c_str());
  return check && !plausible ? 1 : 0;
}
