// Run time against error for every simulator (docs/accuracy.md). For each reference case and
// each simulator that the case distinguishes, the time step is swept and the wall time of the
// run and its error against the reference are written as CSV (one file per case, under the
// directory given as the first argument); bench/accuracy/plot.py draws error against run time.
//
//   impact     binary Hertz impact, e = 0.5: restitution, contact time, peak force against the
//              damped Hertz (or linear) law integrated independently (tests/support/reference.hpp)
//   oblique    sphere on a plane in gross sliding: rebound spin and tangential restitution
//              against the closed form (Maw, Barber & Fawcett 1976)
//   rotation   torque-free top I = diag(1, 2, 3): energy and angular-momentum drift and
//              orientation error against the Jacobi elliptic solution, per rotation scheme
//   bulk       packing fraction of a poured bed per rolling model against the same scene at
//              0.02 T_R, over several random seeds
//   heap       flank angle of a heap left by a collapsing column, per rolling model, against
//              the same scene at 0.02 T_R, over several random seeds
//   shape      a cylinder and a spheroid of aspect ratio 2 inscribed with 1, 2, 3, 5, 10, 20
//              elements: volume and surface deviation against the solid, next to the cost of
//              a settled bed of 500 such clumps
#include <pebble/clumps.hpp>
#include <pebble/shape/generate/profile.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <support/impact.hpp>
#include <support/reference.hpp>
#include <support/shaped_bed.hpp>
#include <support/top_run.hpp>
#include <vector>

namespace {

using namespace pebble;
using clock_type = std::chrono::steady_clock;

const std::vector<double> fractions = {0.02, 0.05, 0.1, 0.2, 0.3, 0.5};

/// Wall time of f() [s]: repeated until 50 ms have passed, the mean of the repetitions.
template <class F>
double seconds_of(F&& f) {
  int runs = 0;
  const auto start = clock_type::now();
  double elapsed = 0;
  do {
    f();
    ++runs;
    elapsed = std::chrono::duration<double>(clock_type::now() - start).count();
  } while (elapsed < 0.05);
  return elapsed / runs;
}

std::string name_of(std::string_view a, std::string_view b) {
  return std::string(a) + " + " + std::string(b);
}

double relative(double got, double want) {
  return std::abs(got / want - 1);
}

struct glass_pair {
  materials mats;
  material_id glass;
  glass_pair(double young, double e, double mu) {
    glass = mats.add({.density = 2500, .young_modulus = young, .poisson_ratio = 0.25});
    mats.pair(glass, glass, {.restitution = e, .friction = mu});
  }
};

template <class Contact, class Integrator>
struct law_and_integrator {};

/// Calls f(law_and_integrator<C, I>{}) for every contact law C and integrator I.
template <class F>
void for_each_law_and_integrator(F&& f) {
  f(law_and_integrator<contact::hookean, integrate::velocity_verlet>{});
  f(law_and_integrator<contact::hookean, integrate::symplectic_euler>{});
  f(law_and_integrator<contact::hertz_mindlin, integrate::velocity_verlet>{});
  f(law_and_integrator<contact::hertz_mindlin, integrate::symplectic_euler>{});
}

// --- binary impact -------------------------------------------------------------------------

/// Contact time and peak force of the undamped impact against the closed forms (Hertz:
/// Johnson 1985; linear: pi sqrt(m/k) and v sqrt(m k)), and the restitution of the impact at
/// e = 0.5 against the clamp-aware reference; the error is the largest of the three.
template <class Contact, class Integrator>
void impact_curve(std::ofstream& csv) {
  const double r = 0.005, v = 1, young = 7e10;
  const glass_pair elastic(young, 1, 0), damped(young, 0.5, 0);
  const double e_star = young / (2 * (1 - 0.0625)),
               m_star = 2500 * 4.0 / 3.0 * M_PI * r * r * r / 2;
  const hertz_impact hertz = undamped_hertz_impact(e_star, r / 2, m_star, v);
  // The linear law gets the stiffness that gives the same contact time.
  const double k = m_star * std::pow(M_PI / hertz.contact_time, 2);
  Contact law{};
  double contact_time = hertz.contact_time, peak_force = hertz.max_force, restitution;
  if constexpr (std::is_same_v<Contact, contact::hookean>) {
    law = contact::hookean{.normal_stiffness = k};
    peak_force = v * std::sqrt(m_star * k);
    restitution =
        test::reference_impact(test::hookean_normal_law(k, m_star, 0.5), m_star, v, contact_time)
            .restitution;
  } else {
    restitution = test::reference_impact(test::hertz_normal_law(e_star, r / 2, m_star, 0.5), m_star,
                                         v, contact_time)
                      .restitution;
  }
  const double rayleigh = rayleigh_time(elastic.mats[elastic.glass], r);
  using config = test::bundle<Contact, rolling::none, Integrator>;
  for (double f : fractions) {
    test::measured_impact undamped, got;
    const double s = seconds_of([&] {
      got = test::run_impact<config>(law, damped.mats, damped.glass, std::nullopt, v, f * rayleigh);
    });
    undamped =
        test::run_impact<config>(law, elastic.mats, elastic.glass, std::nullopt, v, f * rayleigh);
    const double de = std::abs(got.restitution - restitution) / restitution,
                 dt = relative(undamped.contact_time, contact_time),
                 df = relative(undamped.max_force, peak_force);
    csv << name_of(Contact::name, Integrator::name) << ',' << f << ',' << s << ','
        << std::max({de, dt, df}) << ',' << de << ',' << dt << ',' << df << '\n';
  }
}

// --- oblique impact ------------------------------------------------------------------------

template <class Contact, class Integrator>
void oblique_curve(std::ofstream& csv) {
  const double r = 0.005, mu = 0.2, e = 0.5, vn = 1, vt = 3, young = 7e10;
  materials mats;
  const auto glass = mats.add({.density = 2500, .young_modulus = young, .poisson_ratio = 0.25});
  const auto rigid = mats.add_rigid();
  mats.pair(glass, glass, {.restitution = e, .friction = mu});
  mats.pair(glass, rigid, {.restitution = e, .friction = mu});
  const double mass = 2500 * 4.0 / 3.0 * M_PI * r * r * r, e_star = young / (1 - 0.0625);
  const double hertz_time = undamped_hertz_impact(e_star, r, mass, vn).contact_time;
  const double k = mass * std::pow(M_PI / hertz_time, 2);
  Contact law{};
  double achieved;
  if constexpr (std::is_same_v<Contact, contact::hookean>) {
    law = contact::hookean{.normal_stiffness = k};
    achieved = test::reference_impact(test::hookean_normal_law(k, mass, e), mass, vn, hertz_time)
                   .restitution;
  } else {
    achieved =
        test::reference_impact(test::hertz_normal_law(e_star, r, mass, e), mass, vn, hertz_time)
            .restitution;
  }
  const double spin = 2.5 * mu * (1 + achieved) * vn / r,
               tangential = 1 - 3.5 * mu * (1 + achieved) * vn / vt;
  const double rayleigh = rayleigh_time(mats[glass], r);
  using config = test::bundle<Contact, rolling::none, Integrator>;
  for (double f : fractions) {
    test::oblique_outcome got;
    const double s = seconds_of(
        [&] { got = test::run_oblique<config>(law, mats, glass, rigid, vn, vt, f * rayleigh); });
    const double dw = relative(got.angular_velocity.y(), spin),
                 dt = relative((got.velocity.x() - r * got.angular_velocity.y()) / vt, tangential);
    csv << name_of(Contact::name, Integrator::name) << ',' << f << ',' << s << ','
        << std::max(dw, dt) << ',' << dw << ',' << dt << '\n';
  }
}

// --- torque-free top -----------------------------------------------------------------------

template <class Rotation>
void rotation_curve(std::ofstream& csv) {
  for (int steps : {25, 50, 100, 200, 400, 800, 1600}) {
    const test::top_run got = test::run_top<Rotation>(1.0, 1.0, 10, steps);
    csv << Rotation::name << ',' << steps << ',' << got.seconds << ',' << got.orientation_error
        << ',' << got.energy_drift << ',' << got.momentum_drift << '\n';
  }
}

// --- bulk cases: one scene per seed and step --------------------------------------------

/// What a bulk scene measured, and the wall time of its run.
struct seeded_result {
  double value, seconds;
};

/// A floor of `floor` and four side walls of `side` around the square [0, width]^2, the side
/// walls moving outwards at `side_speed` (zero: a box).
template <class Sim>
void add_square_box(Sim& sim, double width, material_id floor, material_id side,
                    double side_speed) {
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, floor);
  for (int axis = 0; axis < 2; ++axis) {
    const vec3 e = vec3::Unit(axis);
    sim.add_wall(wall::plane{vec3::Zero(), e, -side_speed * e}, side);
    sim.add_wall(wall::plane{width * e, -e, side_speed * e}, side);
  }
}

/// Runs the scene under gravity for `duration` at dt = f T_R (warnings about large steps are
/// the point of the sweep, so they are silenced); returns the wall time of the run.
template <class Sim>
double timed_run(Sim& sim, double f, double duration) {
  sim.gravity({0, 0, -9.81});
  sim.time_step(f * sim.rayleigh_time_step());
  sim.on_warning([](const std::string&) {});
  const auto start = clock_type::now();
  sim.run(duration);
  return std::chrono::duration<double>(clock_type::now() - start).count();
}

/// One CSV row per step and seed: simulator, dt / T_R, seed, seconds, value.
template <class Rolling, class Scene>
void seeded_curve(std::ofstream& csv, int seeds, Scene&& scene) {
  for (double f : {0.02, 0.05, 0.1, 0.2, 0.3, 0.5})
    for (int seed = 1; seed <= seeds; ++seed) {
      const seeded_result got = scene(f, static_cast<unsigned>(seed));
      csv << Rolling::name << ',' << f << ',' << seed << ',' << got.seconds << ',' << got.value
          << '\n';
      csv.flush();
    }
}

// --- bulk: packing fraction of a poured bed ------------------------------------------------

/// 400 glass spheres of 10 mm poured from a jittered lattice into a 60 mm square box, run for
/// 0.6 s at dt = f T_R; the packing fraction of the core region.
template <class Rolling>
seeded_result pour(double f, unsigned seed) {
  const double r = 0.005, box = 0.06;
  materials mats;
  const auto glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  mats.pair(glass, glass, {.restitution = 0.5, .friction = 0.5, .rolling_friction = 0.1});
  simulation<test::bundle<contact::hertz_mindlin, Rolling>> sim(mats);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 400; ++n) {
    const int i = n % 5, j = n / 5 % 5, k = n / 25;
    sim.add(shape::sphere{r}, glass,
            vec3(0.008 + i * 0.011 + 1e-3 * u(random), 0.008 + j * 0.011 + 1e-3 * u(random),
                 r + 0.002 + k * 0.011),
            0.3 * vec3(u(random), u(random), u(random)));
  }
  add_square_box(sim, box, glass, glass, 0);
  const double seconds = timed_run(sim, f, 0.6);
  return {core_packing_fraction(sim, box, 2 * r).fraction, seconds};
}

// --- bulk: angle of a small heap ----------------------------------------------------------

/// Angle of a heap's flank from the centres of its spheres: the surface height in rings of
/// width 2r around the heap's axis (highest centre plus r), fitted by a straight line over the
/// rings whose surface stands at least two diameters high (the one-layer skirt of spheres that
/// ran out is left out).
template <class Sim>
double flank_angle(const Sim& sim, const vec3& axis_point, double r) {
  std::vector<double> top(40, 0.0);
  for (std::uint32_t i = 0; i < sim.size(); ++i) {
    const vec3& x = sim.position({i});
    const double ring = std::hypot(x.x() - axis_point.x(), x.y() - axis_point.y()) / (2 * r);
    if (ring < static_cast<double>(top.size()))
      top[static_cast<std::size_t>(ring)] =
          std::max(top[static_cast<std::size_t>(ring)], x.z() + r);
  }
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < top.size(); ++k)
    if (top[k] >= 4 * r) {
      const double rho = (static_cast<double>(k) + 0.5) * 2 * r;
      n += 1;
      sx += rho;
      sy += top[k];
      sxx += rho * rho;
      sxy += rho * top[k];
    }
  if (n < 3) return 0;  // no flank: the spheres spread into a layer
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return std::atan(-slope) * 180 / std::numbers::pi;
}

/// 512 glass spheres of 10 mm on a jittered 8 x 8 x 8 lattice in an 88 mm square column on a
/// rough floor (friction 0.8, rolling friction 0.3); the four side walls move away at 0.5 m/s,
/// the column collapses into a heap; its flank angle after 0.8 s at dt = f T_R.
template <class Rolling>
seeded_result heap(double f, unsigned seed) {
  const double r = 0.005, column = 0.088;
  materials mats;
  const auto glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  const auto floor = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  mats.pair(glass, glass, {.restitution = 0.5, .friction = 0.5, .rolling_friction = 0.1});
  mats.pair(glass, floor, {.restitution = 0.5, .friction = 0.8, .rolling_friction = 0.3});
  simulation<test::bundle<contact::hertz_mindlin, Rolling>> sim(mats);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 512; ++n) {
    const int i = n % 8, j = n / 8 % 8, k = n / 64;
    sim.add(shape::sphere{r}, glass,
            vec3(0.0055 + i * 0.011 + 5e-4 * u(random), 0.0055 + j * 0.011 + 5e-4 * u(random),
                 r + 0.001 + k * 0.011));
  }
  add_square_box(sim, column, floor, glass, 0.5);
  const double seconds = timed_run(sim, f, 0.8);
  return {flank_angle(sim, vec3(column / 2, column / 2, 0), r), seconds};
}

// --- shape fidelity and cost ---------------------------------------------------------------

/// ns per body-step of a settled bed of 500 bodies of shape s, timed over 2000 steps.
template <class Shape>
double bed_cost(const std::string& name, const Shape& s, double spacing) {
  const bench::bed_materials m;
  auto sim = bench::load_shaped(bench::settled_shaped_bed(name, s, 500, spacing), s, m);
  sim.run(100 * sim.time_step());
  const auto start = clock_type::now();
  for (int k = 0; k < 2000; ++k) sim.step();
  return std::chrono::duration<double>(clock_type::now() - start).count() / (2000.0 * 500) * 1e9;
}

/// A cylinder (flat ends: its edges are never reached, the volume tends to that of a capsule)
/// and a prolate spheroid, both of length 2 d, inscribed with n elements; the cost of a bed
/// of the cylinder clumps. (A bed of the spheroid clumps is not timed: their end elements
/// shrink with n, and the time step with them, so their cost is that of the smallest element.)
void shape_table(std::ofstream& csv) {
  const double d = 0.01;
  const std::pair<std::string, shape::generate::profile> solids[] = {
      {"cylinder", shape::generate::cylinder(d, 2)},
      {"spheroid", shape::generate::spheroid(d, d / 2)}};
  for (const auto& [solid_name, solid] : solids)
    for (int n : {1, 2, 3, 5, 10, 20}) {
      // Two to four spheres inscribed in the spheroid do not reach each other: no body.
      if (solid_name == "spheroid" && n > 1 && n < 5) continue;
      const std::string name = solid_name + "-" + std::to_string(n);
      const shape::axisymmetric_clump c = shape::generate::inscribe(name, solid, n);
      const shape::generate::fidelity fit = shape::generate::measure(c, solid);
      csv << solid_name << ',' << n << ',' << fit.volume_error << ',' << fit.surface_deviation / d
          << ',';
      if (solid_name == "cylinder") csv << bed_cost("accuracy_" + name, c, 2.3 * d);
      csv << '\n';
      csv.flush();
    }
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path out = argc > 1 ? argv[1] : "out/accuracy";
  const int seeds = argc > 2 ? std::stoi(argv[2]) : 3;
  // An optional third argument runs one case only (its name as in the list above).
  const std::string only = argc > 3 ? argv[3] : "";
  const auto wanted = [&](const char* name) { return only.empty() || only == name; };
  std::filesystem::create_directories(out);
  if (wanted("impact")) {
    std::ofstream csv(out / "impact.csv");
    csv << "simulator,dt_over_rayleigh,seconds,error,restitution_error,contact_time_error,"
           "peak_force_error\n";
    for_each_law_and_integrator(
        [&]<class Contact, class Integrator>(law_and_integrator<Contact, Integrator>) {
          impact_curve<Contact, Integrator>(csv);
        });
  }
  if (wanted("oblique")) {
    std::ofstream csv(out / "oblique.csv");
    csv << "simulator,dt_over_rayleigh,seconds,error,spin_error,tangential_restitution_error\n";
    for_each_law_and_integrator(
        [&]<class Contact, class Integrator>(law_and_integrator<Contact, Integrator>) {
          oblique_curve<Contact, Integrator>(csv);
        });
  }
  if (wanted("rotation")) {
    std::ofstream csv(out / "rotation.csv");
    csv << "simulator,steps_per_period,seconds,error,energy_drift,momentum_drift\n";
    rotation_curve<integrate::rotation::splitting>(csv);
    rotation_curve<integrate::rotation::direction_cosines>(csv);
    rotation_curve<integrate::rotation::explicit_quaternion>(csv);
  }
  if (wanted("shape")) {
    std::ofstream csv(out / "shape.csv");
    csv << "solid,elements,volume_error,surface_deviation_over_diameter,ns_per_body_step\n";
    shape_table(csv);
  }
  if (wanted("bulk")) {
    std::ofstream csv(out / "bulk.csv");
    csv << "simulator,dt_over_rayleigh,seed,seconds,packing\n";
    seeded_curve<rolling::none>(csv, seeds, pour<rolling::none>);
    seeded_curve<rolling::constant_torque>(csv, seeds, pour<rolling::constant_torque>);
    seeded_curve<rolling::rvd>(csv, seeds, pour<rolling::rvd>);
    seeded_curve<rolling::viscous>(csv, seeds, pour<rolling::viscous>);
  }
  if (wanted("heap")) {
    std::ofstream csv(out / "heap.csv");
    csv << "simulator,dt_over_rayleigh,seed,seconds,angle_degrees\n";
    seeded_curve<rolling::none>(csv, seeds, heap<rolling::none>);
    seeded_curve<rolling::constant_torque>(csv, seeds, heap<rolling::constant_torque>);
    seeded_curve<rolling::rvd>(csv, seeds, heap<rolling::rvd>);
    seeded_curve<rolling::viscous>(csv, seeds, heap<rolling::viscous>);
  }
  std::printf("wrote the CSV files in %s\n", out.c_str());
}
