#pragma once
// One run of the seed coater (coater_vessel.hpp): the bundles (Hertz-Mindlin; spheres with
// EDEM's standard rolling friction, clumps without), the cases of the paper, the corn-kernel
// clumps, and run_coater, which pours the seeds onto the turning base, lets the flow develop,
// then measures it in two checkpointed phases; run_case picks the simulator or reads a
// finished run back.
#include <pebble/clumps.hpp>
#include <pebble/pebble.hpp>
#include <pebble/shape/generate/filled_solid.hpp>
#include <pebble/shape/generate/tapered_ellipsoid.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <coater_result.hpp>
#include <coater_vessel.hpp>
#include <common/checkpointed_run.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <shared/stepping_clock.hpp>
#include <string>
#include <type_traits>
#include <vector>

namespace study {

using namespace pebble;

template <class Shape, class Rolling>
struct coater_bundle : pebble::defaults {
  using contact = pebble::contact::hertz_mindlin;
  using rolling = Rolling;
  using shape = Shape;
  using walls = pebble::walls<pebble::wall::cylinder, pebble::wall::disc, pebble::wall::rectangle>;
};
/// The paper's spheres take EDEM's standard rolling friction (a coefficient, as its Table 2
/// gives); its clumps carry the shape instead, without rolling friction. The spheres also come
/// with the bounded constant torque against the pair's relative rolling (Ai et al.'s type A),
/// to tell what in EDEM's model the bed responds to.
using sphere_coater = simulation<coater_bundle<shape::sphere, rolling::edem_standard>>;
using relative_rolling_coater = simulation<coater_bundle<shape::sphere, rolling::constant_torque>>;
using clump_coater = simulation<coater_bundle<shape::clump, rolling::none>>;

/// A case: spheres with a seed-seed rolling friction, or clumps of `elements` spheres.
struct case_parameters {
  std::string name;
  int elements = 1;  ///< 1: spheres
  double rolling_friction = 0;
  bool relative_rolling = false;  ///< spheres with rolling::constant_torque
};

/// The paper's cases: spheres with rolling friction 0.01 to 0.3, clumps of 5 to 20 spheres; and
/// the spheres again with the constant torque (the same names after "ct-").
inline const std::vector<case_parameters>& paper_cases() {
  static const std::vector<case_parameters> all = [] {
    std::vector<case_parameters> cases{
        {"spheres-0.01", 1, 0.01}, {"spheres-0.05", 1, 0.05}, {"spheres-0.1", 1, 0.1},
        {"spheres-0.2", 1, 0.2},   {"spheres-0.3", 1, 0.3},   {"clumps-5", 5, 0},
        {"clumps-10", 10, 0},      {"clumps-15", 15, 0},      {"clumps-20", 20, 0}};
    for (std::size_t k = 0; k < 5; ++k) {
      case_parameters c = cases[k];
      c.name = "ct-" + c.name;
      c.relative_rolling = true;
      cases.push_back(c);
    }
    return cases;
  }();
  return all;
}

/// The case of paper_cases() called `name` (a name study::choices has accepted).
inline const case_parameters& case_named(const std::string& name) {
  return *std::find_if(paper_cases().begin(), paper_cases().end(),
                       [&](const case_parameters& c) { return c.name == name; });
}

/// The seeds: 7.5 mm +- 3 % (a normal distribution, cut at the sieve's 7.1 and 8.0 mm).
inline insert::size_distribution seed_sizes() {
  return insert::size_distribution::normal(7.5e-3, 0.03 * 7.5e-3, 7.1e-3, 8.0e-3);
}

/// The corn kernel the clumps fill (the paper scanned one by X-ray tomography; its shape is not
/// published): a tapered ellipsoid 11.5 mm long, 8.1 mm wide and 5.0 mm thick at its widest,
/// its cross sections wider towards the crown (scaled by 1 + 0.4 x / a); the fill scales each
/// copy to its drawn equivalent diameter.
inline shape::generate::tapered_ellipsoid corn_kernel() {
  return {.a = 5.75e-3, .b = 3.8e-3, .c = 2.35e-3, .taper = 0.4};
}

struct coater_plan {
  coater_vessel vessel;
  std::size_t particles = 4200;
  double measure_from = 1, end = 4;  ///< the measuring window [s] (the paper runs 25 s)
  double sample_interval = 0.004;    ///< the paper's video frame [s]
  double frame_interval = 0.25;      ///< ParaView frames [s]
  unsigned threads = 1;
};

/// The histograms' bins: 11 (the paper's number) of 0.2 m/s from -1.1 to 1.1 m/s.
constexpr int histogram_bins = 11;
constexpr double histogram_low = -1.1, histogram_high = 1.1;
constexpr double histogram_width = (histogram_high - histogram_low) / histogram_bins;

/// The drive's torque about the axis: minus the seeds' torque on the base (wall_id<disc> 0).
template <class Simulation>
double drive_torque(const Simulation& s) {
  return -s.wall_torque(wall_id<wall::disc>{0}, vec3::Zero()).z();
}

/// The drive's torque averaged over the samples.
struct torque_average {
  double sum = 0;
  double samples = 0;
  template <class Simulation>
  void operator()(const Simulation& s) {
    sum += drive_torque(s);
    samples += 1;
  }
  double mean() const { return samples > 0 ? sum / samples : 0; }
  template <class Archive>
  void persist(Archive& a) {
    a(sum, samples);
  }
};

/// A cube's findings from the two grids (one histogram each: radial, tangential).
template <class Grid>
cell_findings findings_of(const Grid& radial, const Grid& tangential, std::size_t cell) {
  const cell_statistics r = radial.statistics(cell), t = tangential.statistics(cell);
  const auto mode = [](const std::vector<double>& h) {
    const auto fullest = std::max_element(h.begin(), h.end()) - h.begin();
    return histogram_low + (static_cast<double>(fullest) + 0.5) * histogram_width;
  };
  return {.particles = r.particles,
          .coordination = r.coordination,
          .mean_radial = r.mean_velocity.x(),
          .radial_deviation = r.velocity_deviation.x(),
          .mean_tangential = r.mean_velocity.y(),
          .tangential_deviation = r.velocity_deviation.y(),
          .mode_radial = mode(r.histogram),
          .mode_tangential = mode(t.histogram)};
}

template <class Simulation>
coater_result run_coater(const case_parameters& which, int seed, const coater_plan& plan,
                         const examples::checkpointing& c) {
  constexpr bool spheres = std::is_same_v<typename Simulation::shape_type, shape::sphere>;
  materials mats;
  const auto corn = mats.add({.density = 1163, .shear_modulus = 1e7, .poisson_ratio = 0.25});
  const auto steel = mats.add({.density = 7800, .shear_modulus = 7e10, .poisson_ratio = 0.3});
  mats.pair(corn, corn,
            {.restitution = 0.6, .friction = 0.3, .rolling_friction = which.rolling_friction});
  mats.pair(corn, steel,
            {.restitution = 0.69, .friction = 0.3, .rolling_friction = spheres ? 0.01 : 0.0});

  Simulation sim(mats);
  sim.threads(plan.threads);
  sim.gravity({0, 0, -9.81});
  plan.vessel.add_walls(sim, steel);

  coater_result r;
  insert::random_stream random(static_cast<std::uint64_t>(seed));
  insert::fill_report filled;
  double smallest = 0.5 * 7.1e-3;
  if constexpr (spheres) {
    filled = insert::fill(sim, plan.vessel.fill_region(), seed_sizes(), corn,
                          insert::fill_target::count(plan.particles), random);
  } else {
    const auto kernel = shape::generate::fill_solid("corn-" + std::to_string(which.elements),
                                                    corn_kernel(), which.elements);
    r.volume_error = kernel.volume_error;
    r.surface_rms = kernel.rms_deviation;
    const insert::clump_sizes<shape::clump> sizes{kernel.shape, seed_sizes()};
    for (const auto& e : kernel.shape.elements())
      smallest = std::min(smallest, e.radius * 7.1e-3 / sizes.template_diameter());
    filled = insert::fill(sim, plan.vessel.fill_region(), sizes, corn,
                          insert::fill_target::count(plan.particles), random);
  }
  if (!filled.complete) {
    std::fprintf(stderr, "%s: the vessel took only %zu seeds\n", c.directory.string().c_str(),
                 filled.placed);
    std::exit(1);
  }
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(0.2 * smallest);

  stepping_clock clock;
  auto series =
      every(0.01, io::series_writer<Simulation>(c.directory / "drive.csv",
                                                {{"drive_torque_Nm", drive_torque<Simulation>},
                                                 {"kinetic_j", [](const Simulation& s) {
                                                    return observe(s).kinetic_translational +
                                                           observe(s).kinetic_rotational;
                                                  }}}));
  auto frames = every(plan.frame_interval, io::vtk_writer{c.directory / "vessel"});
  using grid = sampling_grid<boxes_about_axis>;
  auto radial = every(plan.sample_interval,
                      grid(plan.vessel.cells(),
                           component_histogram{0, histogram_low, histogram_high, histogram_bins}));
  auto tangential =
      every(plan.sample_interval,
            grid(plan.vessel.cells(),
                 component_histogram{1, histogram_low, histogram_high, histogram_bins}));
  auto torque = every(plan.sample_interval, torque_average{});
  const std::size_t resumed = examples::resume_phase(c, {"develop", "measure"});
  if (resumed != 1)
    examples::run_phase(
        sim, c, "develop", resumed == 0, [](const Simulation&) { return false; },
        [&] { return plan.measure_from; }, clock, series, frames);
  examples::run_phase(
      sim, c, "measure", resumed == 1, [](const Simulation&) { return false; },
      [&] { return plan.end; }, clock, series, frames, radial, tangential, torque);

  r.case_name = which.name;
  r.elements = which.elements;
  r.rolling_friction = which.rolling_friction;
  r.seed = seed;
  r.particles = static_cast<int>(sim.size());
  for (const auto p : sim.particles()) {
    r.mass += sim.mass(p);
    const vec3& x = sim.position(p);
    r.escaped += std::hypot(x.x(), x.y()) > plan.vessel.radius || x.z() < 0;
  }
  r.measured_from = plan.measure_from;
  r.measured_to = sim.time();
  r.after = findings_of(radial.observer(), tangential.observer(), 0);
  r.before = findings_of(radial.observer(), tangential.observer(), 1);
  r.drive_torque = torque.observer().mean();
  r.steps = clock.steps();
  r.time_step = sim.time_step();
  r.wall = clock.seconds();
  r.us_per_particle_step = 1e6 * r.wall / (r.steps * r.particles);
  write_records(c.directory / "result.csv", std::vector{r});

  // The four histograms: after and before the baffle, radial and tangential.
  const std::array<std::vector<double>, 4> h{
      radial.observer().statistics(0).histogram, tangential.observer().statistics(0).histogram,
      radial.observer().statistics(1).histogram, tangential.observer().statistics(1).histogram};
  std::vector<std::string> rows;
  for (std::size_t k = 0; k < histogram_bins; ++k) {
    const double low = histogram_low + static_cast<double>(k) * histogram_width;
    char row[256];
    std::snprintf(row, sizeof row, "%.3f,%.3f,%.6g,%.6g,%.6g,%.6g", low, low + histogram_width,
                  h[0][k], h[1][k], h[2][k], h[3][k]);
    rows.emplace_back(row);
  }
  write_csv(c.directory / "histograms.csv",
            "bin_low_m_s,bin_high_m_s,after_radial,after_tangential,before_radial,"
            "before_tangential",
            rows);
  return r;
}

/// The loose outcome the test suite accepts: no seed escaped, seeds in both cubes, moving with
/// the base (a mean tangential velocity above 0) and slower than its rim, the drive turning the
/// base against them.
inline bool plausible(const coater_result& r, double rim_speed) {
  const auto in_range = [&](const cell_findings& c) {
    return c.particles > 0 && c.mean_tangential > 0 && c.mean_tangential < rim_speed &&
           std::abs(c.mean_radial) < rim_speed;
  };
  const bool ok = r.escaped == 0 && in_range(r.after) && in_range(r.before) && r.drive_torque > 0;
  if (!ok)
    std::fprintf(stderr,
                 "check failed: %s seed %d: escaped %d, seeds in the cubes %.1f / %.1f, after: "
                 "v_r %.2f v_t %.2f m/s, before: v_r %.2f v_t %.2f m/s, drive %.3f N m\n",
                 r.case_name.c_str(), r.seed, r.escaped, r.after.particles, r.before.particles,
                 r.after.mean_radial, r.after.mean_tangential, r.before.mean_radial,
                 r.before.mean_tangential, r.drive_torque);
  return ok;
}

/// The run `which` with `seed` in c.directory: read back when resuming a finished run,
/// otherwise run (resumed from its checkpoint with c.resume).
inline coater_result run_case(const case_parameters& which, int seed, const coater_plan& plan,
                              const examples::checkpointing& c) {
  std::filesystem::create_directories(c.directory);
  const auto done = read_records<coater_result>(c.directory / "result.csv");
  if (c.resume && done.size() == 1) return done.front();
  if (which.elements == 1 && which.relative_rolling)
    return run_coater<relative_rolling_coater>(which, seed, plan, c);
  if (which.elements == 1) return run_coater<sphere_coater>(which, seed, plan, c);
  return run_coater<clump_coater>(which, seed, plan, c);
}

}  // namespace study
