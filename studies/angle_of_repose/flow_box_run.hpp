#pragma once
// One run of the flow box (flow_box.hpp): the bundle (Hertz-Mindlin with EDEM's damping, RVD
// rolling friction, planes and plates), the cases of Santos et al. (a shape and its interaction
// parameters), and run_box, which fills the box, lets the particles settle, opens the gates,
// runs to the second rest in two checkpointed phases and measures the piles; run_case picks the
// shape's simulator or reads a finished run back. Used by the study and by its calibration.
#include <pebble/clumps.hpp>
#include <pebble/pebble.hpp>
#include <pebble/shape/generate/equal_spheres.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <common/checkpointed_run.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <flow_box.hpp>
#include <limits>
#include <repose_result.hpp>
#include <shared/stepping_clock.hpp>
#include <string>
#include <type_traits>
#include <vector>

namespace study {

using namespace pebble;

template <class Shape>
struct flow_box_bundle : pebble::defaults {
  using contact = pebble::contact::hertz_mindlin;
  using rolling = pebble::rolling::rvd;
  using shape = Shape;
  using walls = pebble::walls<pebble::wall::plane, pebble::wall::rectangle>;
};

/// A case: a shape and the interaction parameters. The papers give the rolling friction in mm,
/// a lever arm (pebble's rolling_friction_length); EDEM takes a dimensionless coefficient
/// multiplied by the contact's R* (pebble's rolling_friction). Which of the two Santos et al.
/// typed into EDEM is not said, so the cases come in both readings.
struct case_parameters {
  std::string name;
  int shape;
  double e_pp, friction_pp, rolling_pp;  ///< particle-particle: e, mu_s, rolling friction
  double e_pw, friction_pw, rolling_pw;  ///< particle-wall
  bool rolling_is_coefficient = false;   ///< rolling_* are EDEM's mu_r, not lengths [m]
};

/// The paper's cases: Table 1 (Zhou et al.'s calibrated glass beads) for the four shapes, Table
/// 4 for the recalibrated spheres; the rolling frictions read as lengths (the names as the
/// paper's) and read as EDEM's coefficients (the same names after "edem-": 0.05 mm becomes mu_r
/// = 0.05, a lever arm of 0.125 mm between two 10 mm beads, R* = 2.5 mm; a wall's 0.1 mm becomes
/// 0.1 of a bead's 5 mm, 0.5 mm).
inline const std::vector<case_parameters>& paper_cases() {
  static const std::vector<case_parameters> all = [] {
    std::vector<case_parameters> lengths{
        {"shape-1", 1, 0.5, 0.4, 0.05e-3, 0.25, 0.6, 0.1e-3},
        {"shape-2", 2, 0.5, 0.4, 0.05e-3, 0.25, 0.6, 0.1e-3},
        {"shape-3", 3, 0.5, 0.4, 0.05e-3, 0.25, 0.6, 0.1e-3},
        {"shape-4", 4, 0.5, 0.4, 0.05e-3, 0.25, 0.6, 0.1e-3},
        {"spheres-for-2", 1, 0.25, 0.9, 0.10e-3, 0.25, 0.6, 0.40e-3},
        {"spheres-for-3", 1, 0.25, 0.8, 0.15e-3, 0.25, 0.6, 0.30e-3},
        {"spheres-for-4", 1, 0.25, 0.9, 0.15e-3, 0.25, 0.6, 0.40e-3}};
    std::vector<case_parameters> both = lengths;
    for (auto c : lengths) {
      c.name = "edem-" + c.name;
      c.rolling_pp *= 1e3, c.rolling_pw *= 1e3;  // the number in mm, as a coefficient
      c.rolling_is_coefficient = true;
      both.push_back(c);
    }
    return both;
  }();
  return all;
}

/// The case of paper_cases() called `name` (a name study::choices has accepted).
inline const case_parameters& case_named(const std::string& name) {
  return *std::find_if(paper_cases().begin(), paper_cases().end(),
                       [&](const case_parameters& c) { return c.name == name; });
}

/// The paper's particle numbers (Figure 7).
inline int paper_count(int shape) {
  return std::array{2000, 5200, 4200, 4000}.at(shape - 1);
}

struct box_plan {
  flow_box box;
  double scale = 1;
  double flow_limit = 6;  ///< simulated time after the gates open, at most [s] (the paper: 6 s)
  unsigned threads = 1;
  bool plain_rvd = false;  ///< RVD without its bound near rest (docs/physics/rolling.md)
};

/// What the settle phase found, carried by every checkpoint.
struct findings {
  double rest_time = 0, bed_height = 0, opened_at = 0;
  template <class Simulation>
  void operator()(const Simulation&) const noexcept {}
  template <class Archive>
  void persist(Archive& a) {
    a(rest_time, bed_height, opened_at);
  }
};

/// Whether the particles' translational kinetic energy is that of all of them moving at
/// `speed` or less.
template <class Simulation>
bool slower_than(const Simulation& s, double speed) {
  double mass = 0;
  for (const auto p : s.particles()) mass += s.mass(p);
  return observe(s).kinetic_translational <= 0.5 * mass * speed * speed;
}

/// The flank angle, or NaN with no angle to fit (fewer than three points on the flank).
inline repose_angle flank_angle(const std::vector<surface_point>& points) {
  const auto flank = flank_points(points, 0.15, 0.85);
  if (flank.size() < 3)
    return {.degrees = std::numeric_limits<double>::quiet_NaN(),
            .uncertainty = std::numeric_limits<double>::quiet_NaN()};
  return fit_surface_angle(flank);
}

template <class Shape>
repose_result run_box(const case_parameters& which, int seed, const box_plan& plan,
                      const examples::checkpointing& c) {
  using box_sim = simulation<flow_box_bundle<Shape>>;
  materials mats;
  const auto glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  const auto pane = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  const auto pair = [&](double e, double friction, double rolling) {
    return which.rolling_is_coefficient
               ? pair_parameters{.restitution = e,
                                 .friction = friction,
                                 .rolling_friction = rolling}
               : pair_parameters{
                     .restitution = e, .friction = friction, .rolling_friction_length = rolling};
  };
  mats.pair(glass, glass, pair(which.e_pp, which.friction_pp, which.rolling_pp));
  mats.pair(glass, pane, pair(which.e_pw, which.friction_pw, which.rolling_pw));

  flow_box box = plan.box;
  box.length *= plan.scale;
  // The restitutions are EDEM inputs: EDEM's damping formula, which achieves 0.55 for 0.5 and
  // 0.36 for 0.25 (docs/physics/contact.md), not pebble's default rule.
  box_sim sim(mats, contact::hertz_mindlin{.damping = contact::damping_rule::edem_formula},
              rolling::rvd{.bounded = !plan.plain_rvd});
  sim.threads(plan.threads);
  sim.gravity({0, 0, -9.81});
  box.add_walls(sim, pane);

  const shape::clump grain = shape::generate::santos_particle(which.shape);
  const auto count = static_cast<std::size_t>(
      std::llround(paper_count(which.shape) * plan.scale * box.thickness / flow_box{}.thickness));
  // A cloud at a solid fraction of 0.2 over the plate and the gates.
  const double cloud =
      static_cast<double>(count) * grain.volume() / (0.2 * box.length * box.thickness);
  insert::random_stream random(static_cast<std::uint64_t>(seed));
  const auto region = box.above_plate(cloud);
  insert::fill_report filled;
  if constexpr (std::is_same_v<Shape, shape::sphere>)
    filled = insert::fill(sim, region, insert::size_distribution::single(0.01), glass,
                          insert::fill_target::count(count), random);
  else
    filled = insert::fill(sim, region,
                          insert::clump_sizes<shape::clump>{
                              grain, insert::size_distribution::single(2 * grain.bounding_radius()),
                              insert::clump_diameter::bounding},
                          glass, insert::fill_target::count(count), random);
  if (!filled.complete) {
    std::fprintf(stderr, "%s: the cloud took only %zu particles\n", c.directory.string().c_str(),
                 filled.placed);
    std::exit(1);
  }
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& e : grain.elements()) smallest = std::min(smallest, e.radius);
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(0.2 * smallest);

  findings found;
  stepping_clock clock;
  auto energy = every(
      0.01,
      io::series_writer<box_sim>(
          c.directory / "energy.csv",
          {{"kinetic_translational_j",
            [](const box_sim& s) { return observe(s).kinetic_translational; }},
           {"kinetic_rotational_j", [](const box_sim& s) { return observe(s).kinetic_rotational; }},
           {"on_plate", [&](const box_sim& s) {
              double n = 0;
              for (const auto p : s.particles()) n += s.position(p).z() > box.plate_height;
              return n;
            }}}));
  auto frames = every(0.1, io::vtk_writer{c.directory / "box"});
  const auto check_every = static_cast<std::uint64_t>(std::llround(0.05 / sim.time_step()));
  const std::size_t resumed = examples::resume_phase(c, {"settle", "flow"});
  if (resumed != 1) {
    // The first rest: the particles slower than 5 mm/s on the closed plate, after 0.2 s.
    const auto at_rest = [&](const box_sim& s) {
      return s.time() > 0.2 && s.steps() % check_every == 0 && slower_than(s, 5e-3);
    };
    examples::run_phase(
        sim, c, "settle", resumed == 0, at_rest, [] { return 3.0; }, found, clock, energy, frames);
    found.rest_time = sim.time();
    const auto surface = surface_points(
        sim, surface_profile<insert::box_region>{box.above_plate(1), vec3::UnitX(), vec3::UnitZ(),
                                                 -0.5 * box.length, 0.5 * box.length, 0.01});
    for (const auto& p : surface)
      found.bed_height += (p.height - box.plate_height) / static_cast<double>(surface.size());
    for (const auto gate : box.gates) sim.set_wall_enabled(gate, false);
    found.opened_at = sim.time();
  }
  // The second rest: as slow again, looked for from 1 s after the opening (or from the limit's
  // half, for a short limit).
  const double earliest = std::min(1.0, 0.5 * plan.flow_limit);
  const auto at_rest = [&](const box_sim& s) {
    return s.time() > found.opened_at + earliest && s.steps() % check_every == 0 &&
           slower_than(s, 5e-3);
  };
  examples::run_phase(
      sim, c, "flow", resumed == 1, at_rest, [&] { return found.opened_at + plan.flow_limit; },
      found, clock, energy, frames);

  repose_result r;
  r.case_name = which.name;
  r.shape = which.shape;
  r.seed = seed;
  r.particles = static_cast<int>(sim.size());
  r.elements = static_cast<int>(grain.elements().size());
  r.bed_height = found.bed_height;
  r.rest_time = found.rest_time;
  r.flow_time = sim.time() - found.opened_at;
  r.settled = slower_than(sim, 5e-3);
  for (const auto p : sim.particles()) {
    const vec3& x = sim.position(p);
    r.retained += x.z() > box.plate_height;
    r.escaped +=
        std::abs(x.x()) > 0.5 * box.length || x.y() < 0 || x.y() > box.thickness || x.z() < 0;
  }
  // A band of one particle diameter at each face, bins of one diameter.
  const double band = 2 * grain.bounding_radius();
  const auto angle = [&](int side, bool front, bool on_plate) {
    return flank_angle(surface_points(sim, box.flank(side, front, on_plate, band, band)));
  };
  const repose_angle lf = angle(0, true, false), lb = angle(0, false, false),
                     rf = angle(1, true, false), rb = angle(1, false, false);
  r.pile_lf = lf.degrees, r.pile_lb = lb.degrees, r.pile_rf = rf.degrees, r.pile_rb = rb.degrees;
  r.pile_lf_error = lf.uncertainty, r.pile_lb_error = lb.uncertainty;
  r.pile_rf_error = rf.uncertainty, r.pile_rb_error = rb.uncertainty;
  r.plate_lf = angle(0, true, true).degrees, r.plate_lb = angle(0, false, true).degrees;
  r.plate_rf = angle(1, true, true).degrees, r.plate_rb = angle(1, false, true).degrees;
  r.steps = clock.steps();
  r.time_step = sim.time_step();
  r.wall = clock.seconds();
  r.us_per_particle_step = 1e6 * r.wall / (r.steps * r.particles);
  write_records(c.directory / "result.csv", std::vector{r});
  return r;
}

/// The loose outcome the test suite accepts: nothing escaped, a heap left on the plate, and
/// piles standing at an angle between 15 and 70 degrees. (The second rest need not come before
/// the time limit: spheres keep trickling off the plate's heap for seconds.)
inline bool plausible(const repose_result& r) {
  const bool ok = r.escaped == 0 && r.retained > 0 && r.pile_angle() > 15 && r.pile_angle() < 70;
  if (!ok)
    std::fprintf(stderr,
                 "check failed: %s seed %d: escaped %d, settled %d, retained %d, pile %.1f deg\n",
                 r.case_name.c_str(), r.seed, r.escaped, r.settled, r.retained, r.pile_angle());
  return ok;
}

/// The run `which` with `seed` in c.directory: read back when resuming a finished run,
/// otherwise run (resumed from its checkpoint with c.resume).
inline repose_result run_case(const case_parameters& which, int seed, const box_plan& plan,
                              const examples::checkpointing& c) {
  std::filesystem::create_directories(c.directory);
  const auto done = read_records<repose_result>(c.directory / "result.csv");
  if (c.resume && done.size() == 1) return done.front();
  if (which.shape == 1) return run_box<shape::sphere>(which, seed, plan, c);
  return run_box<shape::clump>(which, seed, plan, c);
}

}  // namespace study
