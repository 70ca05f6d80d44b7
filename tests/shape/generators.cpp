// Clump generators and clump files.
#include <pebble/io/clump_file.hpp>
#include <pebble/shape/generate/equal_spheres.hpp>
#include <pebble/shape/generate/profile.hpp>
#include <pebble/shape/generate/sand.hpp>

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <support/approx.hpp>
#include <support/errors.hpp>

namespace {

using namespace pebble;
using namespace pebble::shape;
namespace gen = pebble::shape::generate;

using test::message_of;

}  // namespace

TEST_CASE("inscribed axisymmetric clumps approach their solids as elements are added") {
  const double d = 0.01;
  struct solid {
    const char* name;
    gen::profile p;
  };
  const std::vector<solid> solids{{"cylinder k = 2", gen::cylinder(d, 2)},
                                  {"prolate 2:1", gen::spheroid(d, d / 2)},
                                  {"taper", gen::cone(2 * d, d / 2, d / 4)}};
  for (const auto& s : solids) {
    CAPTURE(std::string(s.name));
    double previous = 1, previous_volume = 1;
    // From 5 elements: fewer, inscribed in the spheroids, do not reach each other.
    for (int n : {5, 10, 20, 40}) {
      const auto c = gen::inscribe(s.name, s.p, n);
      const auto f = gen::measure(c, s.p);
      CAPTURE(n);
      // Inscribed: never more volume than the solid, and closer to it with every refinement;
      // the surface deviation never grows (at flat ends it is set by the corners).
      CHECK(f.volume_error < 1e-9);
      CHECK(-f.volume_error < previous_volume);
      CHECK(f.surface_deviation <= previous + 1e-12);
      previous = f.surface_deviation;
      previous_volume = -f.volume_error;
    }
  }
  // An oblate spheroid has its short axis as the symmetry axis: spheres centred on it cannot
  // be wider than the half-thickness, so the clump stays a stack near the axis whatever n.
  const gen::profile oblate = gen::spheroid(d / 4, d / 2);
  const auto flat = gen::measure(gen::inscribe("oblate 1:2", oblate, 20), oblate);
  CHECK(flat.volume_error < -0.7);
  // Two elements touching the ends of a cylinder of aspect 2: spheres of the cylinder's radius.
  const auto two = gen::inscribe("two", gen::cylinder(d, 2), 2);
  CHECK(two.elements()[0].radius == doctest::Approx(d / 2));
  CHECK(two.elements()[1].offset - two.elements()[0].offset == doctest::Approx(d));
  // The end elements touch the ends: the clump is as long as the solid.
  const auto twenty = gen::inscribe("twenty", gen::cylinder(d, 2), 20);
  const auto& e = twenty.elements();
  CHECK((e.back().offset + e.back().radius) - (e.front().offset - e.front().radius) ==
        doctest::Approx(2 * d));
  // Favier's two-element particle of aspect 1.5.
  const auto pair = gen::pair("pair", d, 1.5);
  CHECK((pair.elements()[1].offset + d / 2) - (pair.elements()[0].offset - d / 2) ==
        doctest::Approx(1.5 * d));
  CHECK(message_of([&] { gen::inscribe("none", gen::cylinder(d, 2), 0); }) ==
        "inscribe 'none': n = 0 elements; allowed range [1, inf)");
}

TEST_CASE("Santos et al.'s Shapes 1 to 4 fit the 10 mm sphere; 2 and 3 match Table 2") {
  constexpr double mm = 1e-3, mm3 = 1e-9, mm2 = 1e-6;
  // Table 2: volume [mm^3], particle surface [mm^2], sphericity.
  const double volume[] = {523.60, 190.85, 260.92, 260.42},
               area[] = {314.16, 169.65, 214.79, 243.96}, psi[] = {1.00, 0.94, 0.92, 0.81};
  for (int k = 1; k <= 4; ++k) {
    CAPTURE(k);
    const clump c = gen::santos_particle(k);
    CHECK(c.type_name() == "santos-shape-" + std::to_string(k));
    CHECK(c.elements().size() == (k == 1 ? 1u : k == 2 ? 2u : 3u));
    // Inside the circumscribing 10 mm sphere (about the centroid, which is its centre here).
    CHECK(c.bounding_radius() <= 5 * mm * (1 + 1e-6));  // the centroid is integrated
    // Measured again, independently of the fit, at a tighter tolerance.
    const auto m = gen::measure_union(c.input_elements(), 1e-6);
    CHECK(gen::sphericity(m.volume, m.area) == pebble::test::relative(psi[k - 1], 0.006));
    if (k == 4) continue;  // see below
    CHECK(m.volume / mm3 == pebble::test::relative(volume[k - 1], 1e-4));
    CHECK(m.area / mm2 == pebble::test::relative(area[k - 1], 1e-4));
  }
  // Shape 4 keeps Table 2's sphericity (V, A = 260.42, 243.96) and touches the 10 mm sphere;
  // three spheres inside it cannot also have the table's volume (docs/physics/clumps.md).
  const clump fourth = gen::santos_particle(4);
  const auto m4 = gen::measure_union(fourth.input_elements(), 1e-6);
  CHECK(gen::sphericity(m4.volume, m4.area) ==
        pebble::test::relative(gen::sphericity(260.42 * mm3, 243.96 * mm2), 1e-5));
  CHECK(fourth.bounding_radius() == pebble::test::relative(5 * mm, 1e-6));
  CHECK(m4.volume < 260.42 * mm3);
  // Shape 2 is two 6 mm spheres 3 mm apart: the fit to V and A, tabulated to 0.01 mm^3 and
  // 0.01 mm^2, finds the radius to 1e-4 and the distance to 2e-4 (3.0005 mm).
  const clump second = gen::santos_particle(2);
  CHECK(second.elements()[0].radius == pebble::test::relative(0.003, 1e-4));
  CHECK((second.elements()[0].centre - second.elements()[1].centre).norm() ==
        pebble::test::relative(0.003, 2e-4));
  CHECK(message_of([] { (void)gen::santos_particle(5); }) ==
        "santos_particle: k = 5 is outside the allowed range [1, 4]");
  // Two equal spheres: the lens and cap formulas against the integrator.
  const double r = 1, s = 1.2, lens = M_PI * (4 * r + s) * (2 * r - s) * (2 * r - s) / 12;
  const auto two = gen::measure_union(gen::arranged(gen::arrangement::pair, r, s));
  CHECK(two.volume == pebble::test::relative(2 * 4.0 / 3 * M_PI - lens, 1e-6));
  CHECK(two.area == pebble::test::relative(2 * 4 * M_PI - 2 * 2 * M_PI * r * (r - s / 2), 1e-6));
}

TEST_CASE("sand-like clumps of 6 to 8 spheres reach their aspect ratio") {
  const double volume = 4.0 / 3 * M_PI * std::pow(0.00017, 3);  // d = 0.34 mm grains
  for (double aspect : {1.11, 1.5, 1.92}) {
    for (int n : {6, 7, 8}) {
      CAPTURE(aspect);
      CAPTURE(n);
      const clump c =
          gen::sand_grain("grain", n, aspect, volume, static_cast<unsigned>(n * 100 + aspect * 10));
      CHECK(c.elements().size() == static_cast<std::size_t>(n));
      CHECK(gen::aspect_ratio(c) == pebble::test::relative(aspect, 0.02));
      CHECK(c.volume() == pebble::test::relative(volume, 2e-3));
    }
  }
  CHECK(message_of([] {
          gen::sand_grain("g", 1, 1.5, 1e-9, 1);
        }).find("sand_grain 'g' elements = 1 is outside") == 0);
}

TEST_CASE("clump files round-trip and report malformed lines") {
  const auto dir = std::filesystem::temp_directory_path() / "pebble_clump_files";
  std::filesystem::remove_all(dir);
  const clump tri = gen::santos_particle(3);
  io::write_clump(dir / "tri.txt", tri);
  const clump again = io::read_clump(dir / "tri.txt", "tri again");
  CHECK(again.volume() == pebble::test::relative(tri.volume(), 1e-4));
  for (int k = 0; k < 3; ++k)
    CHECK(again.principal_inertia()[k] == pebble::test::relative(tri.principal_inertia()[k], 1e-4));
  // World coordinates of a placed particle describe the same body.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(1.1, vec3(1, -2, 0.5).normalized()));
  io::write_clump(dir / "placed.txt", tri, vec3(0.1, 0.2, 0.3), q);
  const clump placed = io::read_clump(dir / "placed.txt", "placed");
  CHECK((placed.centroid() - vec3(0.1, 0.2, 0.3)).norm() < 1e-8);
  CHECK(placed.volume() == pebble::test::relative(tri.volume(), 1e-4));

  const auto bad = [&](const std::string& text) {
    std::ofstream(dir / "bad.txt") << text;
    return message_of([&] { io::read_clump_elements(dir / "bad.txt"); });
  };
  const std::string file = "clump file '" + (dir / "bad.txt").string() + "'";
  CHECK(bad("# ok\n0 0 0 0.001\n0 0 0.001\n") ==
        file + " line 3: 3 numbers; expected four, 'x y z r'");
  CHECK(bad("0 0 0 0.001\n\n0 0 x 0.001\n") ==
        file + " line 3: 'x' is not a finite number; expected 'x y z r'");
  CHECK(bad("0 0 0 0.001 7\n") == file + " line 1: more than four numbers; expected 'x y z r'");
  CHECK(bad("0 0 0 -0.001\n")
            .find(file + " line 1 radius = -0.001 is outside the allowed range (0, inf)") == 0);
  CHECK(bad("# nothing\n\n") == file + " has no elements");
  CHECK(bad("0 0 0 nan\n") == file + " line 1: 'nan' is not a finite number; expected 'x y z r'");
  std::filesystem::remove_all(dir);
}
