// Clumps in: scaled copies keep their mass properties exactly (volume s^3, inertia s^5, checked
// against a fresh integration of the scaled elements), bounding radii against closed forms, and
// fills of both clump kinds with every element inside the region and clear of every element of
// the other bodies, orientations isotropic when random and all alike when given.
#include <pebble/clumps.hpp>
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <support/approx.hpp>
#include <support/bundle.hpp>
#include <support/errors.hpp>
#include <support/gaps.hpp>
#include <support/scenes.hpp>
#include <support/vtk_read.hpp>
#include <vector>

namespace {

using namespace pebble;
using insert::fill_target;
using insert::size_distribution;

const shape::clump& pair_clump() {
  // Two spheres of 1 mm and 0.6 mm radius, centres 1.2 mm apart.
  static const shape::clump c("pair", {{{0, 0, 0}, 1e-3}, {{1.2e-3, 0, 0}, 0.6e-3}});
  return c;
}

}  // namespace

TEST_CASE("a scaled clump has the mass properties of its scaled elements") {
  const shape::clump& c = pair_clump();
  const double s = 1.7;
  const shape::clump big = c.scaled(s, "pair-big");
  CHECK(big.type_name() == "pair-big");
  CHECK(c.scaled(s).type_name() == "pair");
  CHECK(big.volume() == pebble::test::relative(c.volume() * s * s * s, 1e-14));
  for (int k = 0; k < 3; ++k)
    CHECK(big.principal_inertia()[k] ==
          pebble::test::relative(c.principal_inertia()[k] * std::pow(s, 5), 1e-14));
  // Independent: integrate the scaled element list afresh (tolerance 1e-5 of the integration).
  std::vector<shape::element> scaled_elements;
  for (const auto& e : c.input_elements()) scaled_elements.push_back({s * e.centre, s * e.radius});
  const shape::clump fresh("fresh", scaled_elements);
  CHECK(big.volume() == pebble::test::relative(fresh.volume(), 2e-5));
  for (int k = 0; k < 3; ++k)
    CHECK(big.principal_inertia()[k] == pebble::test::relative(fresh.principal_inertia()[k], 5e-5));
  CHECK((big.centroid() - fresh.centroid()).norm() < 1e-5 * 1.2e-3 * s);
  for (std::size_t k = 0; k < 2; ++k)
    CHECK((big.elements()[k].centre - fresh.elements()[k].centre).norm() < 1e-9);

  // Bounding radius about the centroid: the larger of |c_k - centroid| + r_k.
  const double xc = c.centroid().x();
  CHECK(c.bounding_radius() ==
        pebble::test::relative(std::max(xc + 1e-3, 1.2e-3 - xc + 0.6e-3), 1e-12));
  CHECK(big.bounding_radius() == pebble::test::relative(s * c.bounding_radius(), 1e-14));
  CHECK(test::contains(test::message_of([&] { (void)c.scaled(0); }),
                       "clump 'pair' scaled: factor = 0 is outside the allowed range (0, inf)"));

  // Axisymmetric: two equal spheres of radius a with centres 2d apart; the exact union's
  // centroid is midway, so the bounding radius is d + a.
  const shape::axisymmetric_clump rod("rod", {{0, 1e-3}, {1.5e-3, 1e-3}});
  CHECK(rod.bounding_radius() == pebble::test::relative(0.75e-3 + 1e-3, 1e-12));
  const auto rod3 = rod.scaled(3);
  CHECK(rod3.volume() == pebble::test::relative(27 * rod.volume(), 1e-14));
  CHECK(rod3.axial_inertia() == pebble::test::relative(243 * rod.axial_inertia(), 1e-14));
  CHECK(rod3.transverse_inertia() == pebble::test::relative(243 * rod.transverse_inertia(), 1e-14));
  const shape::axisymmetric_clump rod_fresh("rod", {{0, 3e-3}, {4.5e-3, 3e-3}});
  CHECK(rod3.volume() == pebble::test::relative(rod_fresh.volume(), 1e-12));
  CHECK(rod3.transverse_inertia() == pebble::test::relative(rod_fresh.transverse_inertia(), 1e-12));
  for (std::size_t k = 0; k < 2; ++k)
    CHECK(rod3.elements()[k].offset ==
          pebble::test::relative(rod_fresh.elements()[k].offset, 1e-12));
}

TEST_CASE("general clumps fill a box at random orientations, sized by equivalent diameter") {
  const test::glass_and_wall m;
  simulation<test::shaped<shape::clump>> sim(m.mats);
  const shape::clump& c = pair_clump();
  const double d_template = std::cbrt(6 * c.volume() / std::numbers::pi);
  insert::random_stream random(5);
  const insert::box_region box{{0, 0, 0}, {0.03, 0.03, 0.03}};
  const insert::clump_sizes<shape::clump> sizes{
      c, size_distribution::uniform(0.8 * d_template, 1.5 * d_template)};
  const auto report = insert::fill(sim, box, sizes, m.glass, fill_target::count(400), random);
  REQUIRE(report.complete);
  CHECK(sim.size() == 400);
  CHECK(test::smallest_element_gap(sim) >= 0);
  const auto& x = sim.bodies().element_positions();
  const auto& r = sim.bodies().element_radii();
  for (std::size_t e = 0; e < x.size(); ++e) CHECK(box.holds(x[e], r[e]));
  double volume = 0, smallest = 1e9, largest = 0;
  mat3 order = mat3::Zero();  // <a a^T> of the body x axes: I/3 when isotropic
  for (const particle_id p : sim.particles()) {
    const double v = sim.mass(p) / 2500;
    volume += v;
    const double d = std::cbrt(6 * v / std::numbers::pi);
    smallest = std::min(smallest, d);
    largest = std::max(largest, d);
    const vec3 a = sim.orientation(p) * vec3::UnitX();
    order += a * a.transpose() / 400.0;
  }
  CHECK(report.volume == pebble::test::relative(volume, 1e-12));
  CHECK(smallest >= 0.8 * d_template * (1 - 1e-12));
  CHECK(largest <= 1.5 * d_template * (1 + 1e-12));
  CHECK(largest > 1.4 * d_template);  // the range is used
  // Each entry of <a a^T> has a standard error near 0.3 / sqrt(400) = 0.015; 5 of them allowed.
  CHECK((order - mat3::Identity() / 3).cwiseAbs().maxCoeff() < 0.075);
}

TEST_CASE("axisymmetric clumps fill a cylinder; a given orientation is kept; bounding sizes") {
  const test::glass_and_wall m;
  simulation<test::shaped<shape::axisymmetric_clump>> sim(m.mats);
  const shape::axisymmetric_clump rod("rod", {{0, 1e-3}, {1e-3, 1e-3}, {2e-3, 1e-3}});
  insert::random_stream random(9);
  const insert::cylinder_region can{{0, 0, 0}, {0, 0, 1}, 0.01, 0.02};
  const vec3 up = vec3::UnitZ();
  const insert::clump_sizes<shape::axisymmetric_clump> sizes{rod, size_distribution::single(4e-3),
                                                             insert::clump_diameter::bounding, up};
  // Centres 1 mm either side of the centroid, radius 1 mm: the template's bounding diameter is
  // 4 mm, so the copies are the template itself.
  CHECK(sizes.template_diameter() == pebble::test::relative(4e-3, 1e-12));
  const auto report = insert::fill(sim, can, sizes, m.glass, fill_target::count(60), random);
  REQUIRE(report.complete);
  CHECK(test::smallest_element_gap(sim) >= 0);
  for (const particle_id p : sim.particles()) {
    CHECK(sim.orientation(p) == up);
    CHECK(sim.mass(p) == pebble::test::relative(rod.mass(2500), 1e-14));
  }
  const auto& x = sim.bodies().element_positions();
  const auto& r = sim.bodies().element_radii();
  for (std::size_t e = 0; e < x.size(); ++e) CHECK(can.holds(x[e], r[e]));
  CHECK(sim.bodies().types.size() == 1);  // one template, one type
}

TEST_CASE("the VTK frames of clumps carry each element's body type, axis and orientation") {
  const test::glass_and_wall m;
  simulation<test::shaped<shape::clump>> sim(m.mats);
  insert::random_stream random(2);
  const shape::clump& c = pair_clump();
  insert::fill(sim, insert::box_region{{0, 0, 0}, {0.01, 0.01, 0.01}},
               insert::clump_sizes<shape::clump>{c, size_distribution::uniform(2e-3, 3e-3)},
               m.glass, fill_target::count(5), random);
  const auto dir = std::filesystem::temp_directory_path() / "pebble_clump_vtk";
  std::filesystem::remove_all(dir);
  io::vtk_writer write(dir / "clumps");
  write(sim);
  const std::string frame = test::slurp(dir / "clumps_000000.vtp");
  const auto axis = test::data_array(frame, "axis"), type = test::data_array(frame, "clump_type"),
             q = test::data_array(frame, "orientation");
  REQUIRE(type.size() == 10);
  REQUIRE(axis.size() == 30);
  REQUIRE(q.size() == 40);
  const auto& b = sim.bodies();
  for (std::uint32_t e = 0; e < 10; ++e) {
    const std::uint32_t body = b.body_of(e);
    const vec3 expected = b.orientation[body] * vec3::UnitX();
    for (int k = 0; k < 3; ++k) CHECK(axis[3 * e + k] == pebble::test::relative(expected[k], 1e-9));
    CHECK(type[e] == b.classes[b.body_class[body]].type);
    CHECK(q[4 * e] == pebble::test::relative(b.orientation[body].w(), 1e-9));
  }
  CHECK(b.types.size() == 5);  // every scaled copy its own type
}
