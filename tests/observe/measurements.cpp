// Measurements on constructed states with known answers: the angle of a heap's surface built at
// 30 degrees (and a cone measured along two perpendicular directions), its uncertainty growing
// with a known roughness, a flank found between a crest and a toe; residence times of particles
// crossing a region at known speeds; sampling grids whose cells hold particles of known velocities
// (cartesian and cylindrical components, histograms, solid fraction, coordination); the normal
// force distribution of a column at rest (forces m g, 2 m g, ...); and the per-particle and contact
// CSV snapshots.
#include <pebble/clumps.hpp>
#include <pebble/io/cell_writer.hpp>
#include <pebble/io/contact_writer.hpp>
#include <pebble/io/particle_writer.hpp>
#include <pebble/observe/angle_of_repose.hpp>
#include <pebble/observe/contact_statistics.hpp>
#include <pebble/observe/progress.hpp>
#include <pebble/observe/residence.hpp>
#include <pebble/observe/sampling_grid.hpp>
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <support/csv_read.hpp>
#include <support/errors.hpp>
#include <support/scenes.hpp>

using namespace pebble;

namespace {
constexpr double degree = std::numbers::pi / 180;
}

TEST_CASE("the angle of a surface built at 30 degrees, along two directions, with its error") {
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  const double r = 1e-3, slope = std::tan(30 * degree);
  // A cone of slope 30 degrees about the z axis, apex at 40 mm: a column of spheres under each
  // surface point of a 2 mm grid, the top sphere's top on the cone.
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) {
      const double x = 2e-3 * i, y = 2e-3 * j, top = 0.04 - slope * std::hypot(x, y);
      if (top < 2 * r) continue;
      sim.add(shape::sphere{r}, m.glass, {x, y, top - r});
    }
  const auto along = [&](vec3 direction, vec3 across) {
    // A slab 4 mm wide through the axis, the flank from 7 to 29 mm out (the columns at the bins'
    // centres).
    const vec3 low = vec3::Constant(-1) + (1 - 0.002) * across;
    const vec3 high = vec3::Constant(1) - (1 - 0.002) * across;
    return surface_angle(sim, surface_profile<insert::box_region>{
                                  {low, high}, direction, vec3::UnitZ(), 0.007, 0.029, 0.002});
  };
  const repose_angle x = along(vec3::UnitX(), vec3::UnitY());
  const repose_angle y = along(vec3::UnitY(), vec3::UnitX());
  CHECK(x.degrees == pebble::test::relative(30, 1e-9));
  CHECK(y.degrees == pebble::test::relative(30, 1e-9));
  CHECK(x.slope < 0);  // the surface falls along +x on this side of the apex
  CHECK(x.uncertainty < 1e-6);
  CHECK(x.bins == 11);
  // Measured on the other flank (negative positions), the slope rises.
  const repose_angle back = surface_angle(
      sim,
      surface_profile<insert::box_region>{
          {{-1, -0.002, -1}, {1, 0.002, 1}}, vec3::UnitX(), vec3::UnitZ(), -0.029, -0.007, 0.002});
  CHECK(back.slope > 0);
  CHECK(back.degrees == pebble::test::relative(30, 1e-9));

  // Roughness: every other column raised by 0.5 mm; the fit's standard error is then the
  // closed form for alternating residuals +-h/2 over n points: sigma_b = (h/2) sqrt(n / (n - 2)
  // / S_ss), S_ss the spread of the bin centres.
  simulation<test::bundle<>> rough(m.mats);
  const double h = 5e-4;
  for (int i = 0; i < 20; ++i) {
    const double x0 = 2e-3 * i + 1e-3;
    const double top = 0.03 - slope * x0 + (i % 2 == 0 ? h : 0);
    rough.add(shape::sphere{r}, m.glass, {x0, 0, top - r});
  }
  const repose_angle noisy = surface_angle(
      rough, surface_profile<insert::box_region>{
                 {{-1, -1, -1}, {1, 1, 1}}, vec3::UnitX(), vec3::UnitZ(), 0.0, 0.040, 0.002});
  double mean = 0, spread = 0;
  for (int i = 0; i < 20; ++i) mean += (2e-3 * i + 1e-3) / 20;
  for (int i = 0; i < 20; ++i) spread += std::pow(2e-3 * i + 1e-3 - mean, 2);
  // The alternation is not orthogonal to the line exactly; the residuals are h/2 to a part in
  // 20, so the error estimate holds to 10 %.
  const double sigma_b = 0.5 * h * std::sqrt(20.0 / 18.0 / spread);
  CHECK(noisy.uncertainty == pebble::test::relative(sigma_b / (1 + slope * slope) / degree, 0.1));
  CHECK(noisy.degrees == pebble::test::relative(30, 0.02));
  CHECK(test::contains(
      test::message_of([&] {
        surface_angle(rough,
                      surface_profile<insert::box_region>{
                          {{-1, -1, -1}, {1, 1, 1}}, vec3::UnitZ(), vec3::UnitZ(), 0, 1, 0.002});
      }),
      "along must be horizontal"));
  CHECK(test::contains(
      test::message_of([&] {
        surface_angle(
            rough, surface_profile<insert::box_region>{
                       {{-1, -1, -1}, {1, 1, 1}}, vec3::UnitX(), vec3::UnitZ(), 0.5, 0.6, 0.002});
      }),
      "0 bins hold particles; at least 3"));
}

TEST_CASE("a heap's flank read without its crest and its toe, wherever they are") {
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  const double r = 1e-3, slope = std::tan(40 * degree);
  // Columns every 2 mm: a flat crest at 30 mm for x < 10 mm, a 40 degree flank down to a flat
  // toe at 4 mm, which the flank reaches at x = 10 mm + 26 mm / tan 40.
  for (int i = 0; i < 40; ++i) {
    const double x = 2e-3 * i + 1e-3;
    const double top = std::clamp(0.03 - slope * (x - 0.01), 0.004, 0.03);
    sim.add(shape::sphere{r}, m.glass, {x, 0, top - r});
  }
  const auto points = surface_points(
      sim, surface_profile<insert::box_region>{
               {{-1, -1, -1}, {1, 1, 1}}, vec3::UnitX(), vec3::UnitZ(), 0.0, 0.08, 0.002});
  CHECK(points.size() == 40);
  // Over the whole range the plateaus pull the fit far off 40 degrees.
  CHECK(fit_surface_angle(points).degrees < 30);
  const auto flank = flank_points(points, 0.15, 0.85);
  CHECK(flank.size() >= 8);
  for (const auto& p : flank) {
    CHECK(p.height > 0.004 + 0.15 * 0.026 - 1e-12);
    CHECK(p.height < 0.004 + 0.85 * 0.026 + 1e-12);
  }
  CHECK(fit_surface_angle(flank).degrees == pebble::test::relative(40, 1e-9));
  CHECK(test::contains(test::message_of([&] { flank_points(points, 0.5, 0.4); }),
                       "flank_points: high"));
  CHECK(test::contains(test::message_of([&] { flank_points(points, -0.1, 0.4); }),
                       "flank_points: low"));
}

TEST_CASE("residence times of particles crossing a region at known speeds") {
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  sim.time_step(1e-5);
  // No gravity, no contacts: each particle moves at its velocity. The zone is x in [0, 0.1].
  const particle_id slow = sim.add(shape::sphere{1e-3}, m.glass, {-0.05, 0, 0}, {1, 0, 0});
  const particle_id fast = sim.add(shape::sphere{1e-3}, m.glass, {-0.05, 0.01, 0}, {2, 0, 0});
  const particle_id never = sim.add(shape::sphere{1e-3}, m.glass, {-0.05, 0.5, 0}, {1, 0, 0});
  residence_time zone(insert::box_region{{0, -0.1, -0.1}, {0.1, 0.1, 0.1}});
  auto sampled = every(1e-3, std::ref(zone));
  sim.run(0.3, sampled);
  // Inside for 0.1 s and 0.05 s; sampled every 1 ms, each crossing is known to two samples.
  CHECK(zone.time_in(slow) == pebble::test::relative(0.1, 0.02));
  CHECK(zone.time_in(fast) == pebble::test::relative(0.05, 0.04));
  CHECK(zone.time_in(never) == 0);
  CHECK(zone.visits(slow) == 1);
  CHECK(zone.visits(never) == 0);
  const auto s = zone.summary();
  CHECK(s.particles == 3);
  CHECK(s.mean == pebble::test::relative(0.05, 0.03));
  CHECK(s.coefficient_of_variation() > 0.7);
}

TEST_CASE("sampling grids: counts, mean and spread of components, histograms, fractions") {
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  const double r = 1e-3;
  // Cell (0, 0, 0) of a 2 x 1 x 1 grid over [0, 0.02] x [0, 0.01] x [0, 0.01] holds two spheres
  // moving at (1, 0, 0) and (3, 0, 0); cell (1, 0, 0) one at rest.
  sim.add(shape::sphere{r}, m.glass, {0.003, 0.005, 0.005}, {1, 0, 0});
  sim.add(shape::sphere{r}, m.glass, {0.007, 0.005, 0.005}, {3, 0, 0});
  sim.add(shape::sphere{r}, m.glass, {0.015, 0.005, 0.005});
  sampling_grid grid(cartesian_cells{{0, 0, 0}, {0.02, 0.01, 0.01}, {2, 1, 1}},
                     component_histogram{0, 0, 4, 4});
  grid(sim);
  grid(sim);
  const cell_statistics a = grid.statistics(0), b = grid.statistics(1);
  CHECK(a.particles == 2);
  CHECK(a.mean_velocity.x() == doctest::Approx(2));
  CHECK(a.velocity_deviation.x() == doctest::Approx(1));
  CHECK(a.histogram == std::vector<double>{0, 0.5, 0, 0.5});
  const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  CHECK(a.solid_fraction == pebble::test::relative(2 * v / 1e-6, 1e-12));
  CHECK(b.particles == 1);
  CHECK(b.mean_velocity == vec3::Zero());
  CHECK(a.coordination == 0);
  // Written per window: no gravity, no contacts, so every window sees the same cells.
  const auto dir = std::filesystem::temp_directory_path() / "pebble_cells";
  std::filesystem::remove_all(dir);
  sim.time_step(1e-6);
  io::cell_writer cells(
      dir / "cells", sampling_grid(cartesian_cells{{0, 0, 0}, {1, 0.01, 0.01}, {2, 1, 1}}), 1e-4);
  sim.run(2e-4, cells);
  CHECK(cells.files() == 2);
  const auto table = test::read_csv(dir / "cells_000001.csv");
  REQUIRE(table.rows.size() == 2);
  CHECK(table.column("particles") == std::vector<double>{3, 0});
  CHECK(table.column("mean_vx")[0] == doctest::Approx(4.0 / 3.0));
  CHECK(table.column("x") == std::vector<double>{0.25, 0.75});

  // Cylindrical: a sphere at radius 5 mm moving tangentially at 1 m/s (counterclockwise about
  // +z) and outward at 0.5 m/s, at angle 90 degrees from the grid's reference direction.
  simulation<test::bundle<>> turning(m.mats);
  cylindrical_cells layout{{0, 0, 0}, {0, 0, 1}, 0.01, 0.01, {2, 4, 1}};
  sampling_grid spin(layout);
  layout.prepare("test");  // the reference direction is any_perpendicular(axis)
  const vec3 e_u = wall::detail::any_perpendicular(vec3::UnitZ()), e_w = vec3::UnitZ().cross(e_u);
  const vec3 at = 0.0075 * (std::cos(1.0) * e_u + std::sin(1.0) * e_w);  // ring 1, sector 0
  const vec3 e_r = at.normalized(), e_t = vec3::UnitZ().cross(e_r);
  turning.add(shape::sphere{r}, m.glass, at + vec3(0, 0, 0.005), 0.5 * e_r + 1.0 * e_t);
  spin(turning);
  const std::size_t cell = *spin.layout().cell_of(at + vec3(0, 0, 0.005));
  CHECK(cell == 1);  // ring 1 of 2, sector 0 of 4 (1 rad < pi / 2), layer 0
  const cell_statistics c = spin.statistics(cell);
  CHECK(c.mean_velocity.x() == pebble::test::relative(0.5, 1e-12));
  CHECK(c.mean_velocity.y() == pebble::test::relative(1.0, 1e-12));
  CHECK(std::abs(c.mean_velocity.z()) < 1e-12);
  CHECK(spin.layout().volume(1) == doctest::Approx(std::numbers::pi * (1e-4 - 0.25e-4) / 4 * 0.01));
  CHECK(test::contains(test::message_of([] {
                         sampling_grid bad(cartesian_cells{{0, 0, 0}, {1, 1, 1}, {2, 0, 1}});
                       }),
                       "counts[1] = 0; allowed range [1, inf)"));
  CHECK(test::contains(test::message_of([] {
                         sampling_grid bad(cartesian_cells{{0, 0, 0}, {1, 1, 1}, {1, 1, 1}},
                                           component_histogram{0, 0, 1, 0});
                       }),
                       "histogram bins = 0"));
}

TEST_CASE("boxes about an axis: cells turned to their azimuth, components at each particle") {
  const test::glass_and_wall m;
  const double r = 1e-3;
  // One box 0.1 m from the z axis at 90 degrees from x (its radial direction y, its tangential
  // -x), 50 x 20 x 10 mm, centred 25 mm up; a second at 0 degrees.
  boxes_about_axis layout{.boxes = {{0.1, std::numbers::pi / 2, 0.025, {0.05, 0.02, 0.01}},
                                    {0.1, 0, 0.025, {0.05, 0.05, 0.05}}}};
  layout.prepare("test");
  const vec3 e_r(0, 1, 0), e_t(-1, 0, 0), centre(0, 0.1, 0.025);
  CHECK(layout.cell_of(centre + 0.024 * e_r + 0.009 * e_t) == std::optional<std::size_t>(0));
  CHECK(layout.cell_of(centre + 0.026 * e_r) == std::nullopt);  // beyond the radial half-edge
  CHECK(layout.cell_of(centre + 0.011 * e_t) == std::nullopt);  // beyond the tangential one
  CHECK(layout.cell_of(centre + vec3(0, 0, 0.006)) == std::nullopt);
  CHECK(layout.cell_of({0.12, 0.02, 0.03}) == std::optional<std::size_t>(1));
  CHECK(layout.volume(0) == doctest::Approx(1e-5));
  // A particle at angle 0.2 rad in box 1 moving counterclockwise at 1 m/s and inward at 0.45
  // m/s: V_r = V_x cos + V_y sin, V_theta = -V_x sin + V_y cos.
  simulation<test::bundle<>> sim(m.mats);
  const double theta = 0.2;
  const vec3 at(0.1 * std::cos(theta), 0.1 * std::sin(theta), 0.025);
  const vec3 v = -0.45 * vec3(std::cos(theta), std::sin(theta), 0) +
                 1.0 * vec3(-std::sin(theta), std::cos(theta), 0);
  sim.add(shape::sphere{r}, m.glass, at, v);
  sampling_grid radial(layout, component_histogram{0, -1.1, 1.1, 11});
  radial(sim);
  const cell_statistics s = radial.statistics(1);
  CHECK(s.particles == 1);
  CHECK(s.mean_velocity.x() == pebble::test::relative(-0.45, 1e-12));
  CHECK(s.mean_velocity.y() == pebble::test::relative(1.0, 1e-12));
  CHECK(s.histogram[3] == 1);  // bins of 0.2 from -1.1: bin 3 is [-0.5, -0.3)
  CHECK(radial.statistics(0).particles == 0);
  CHECK(test::contains(test::message_of([] {
                         boxes_about_axis bad{.boxes = {{0.1, 0, 0, {0.05, 0, 0.05}}}};
                         bad.prepare("cells");
                       }),
                       "cells: box #0 size[1] = 0"));
  CHECK(test::contains(test::message_of([] {
                         boxes_about_axis bad{.reference = vec3::UnitZ(),
                                              .boxes = {{0.1, 0, 0, {0.05, 0.05, 0.05}}}};
                         bad.prepare("cells");
                       }),
                       "cells: reference"));
}

TEST_CASE("a column at rest: contact forces m g, 2 m g, ...; contacts and particles written") {
  const test::glass_and_wall m;
  simulation<test::bundle<>> sim(m.mats);
  sim.gravity({0, 0, -9.81});
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, m.steel);
  const double r = 2e-3;
  for (int k = 0; k < 4; ++k) sim.add(shape::sphere{r}, m.glass, {0, 0, r + 2 * r * k * 0.999});
  sim.time_step(0.1 * sim.rayleigh_time_step());
  sim.run(0.3);
  const double weight = sim.mass({0}) * 9.81;
  std::vector<double> forces;
  sim.for_each_contact([&](const contact_view& c) {
    forces.push_back(c.normal_force);
    CHECK(std::abs(c.normal.z()) == pebble::test::relative(1, 1e-9));
    CHECK(c.tangential_force.norm() < 1e-6 * weight);
  });
  std::sort(forces.begin(), forces.end());
  REQUIRE(forces.size() == 4);
  for (int k = 0; k < 4; ++k)
    CHECK(forces[static_cast<std::size_t>(k)] == pebble::test::relative((k + 1) * weight, 1e-4));
  const force_distribution dist = normal_force_distribution(sim, 4, 2.0);
  CHECK(dist.contacts == 4);
  CHECK(dist.mean == pebble::test::relative(2.5 * weight, 1e-4));
  // f / <f> = 0.4, 0.8, 1.2, 1.6 in bins of 0.5: one contact in each, density 0.25 / 0.5.
  REQUIRE(dist.density.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) CHECK(dist.density[k] == doctest::Approx(0.5));

  const auto dir = std::filesystem::temp_directory_path() / "pebble_snapshots";
  std::filesystem::remove_all(dir);
  io::contact_writer contacts(dir / "contacts");
  io::particle_writer particles(dir / "particles");
  contacts(sim);
  particles(sim);
  const auto c = test::read_csv(dir / "contacts_000000.csv");
  REQUIRE(c.rows.size() == 4);
  const std::vector<double> partner = c.column("j");
  CHECK(std::count(partner.begin(), partner.end(), -1.0) == 1);  // the floor
  const auto p = test::read_csv(dir / "particles_000000.csv");
  REQUIRE(p.rows.size() == 4);
  CHECK(p.column("radius")[2] == doctest::Approx(r));
  CHECK(p.column("z")[3] == pebble::test::relative(sim.position({3}).z(), 1e-11));

  std::ostringstream out;
  progress_line progress(0.4, &out, 1e-9);
  sim.run(0.01, progress);
  CHECK(progress.lines() > 0);
  CHECK(test::contains(out.str(), "steps/s, about"));
  progress_line silent(0.4, nullptr);
  sim.run(0.001, silent);
  CHECK(silent.lines() == 0);
}
