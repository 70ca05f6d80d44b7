// Mass properties of clumps against closed forms (docs/physics/clumps.md).
#include <pebble/shape/axisymmetric_clump.hpp>
#include <pebble/shape/clump.hpp>
#include <pebble/shape/summed_spheres.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <support/approx.hpp>
#include <support/errors.hpp>

namespace {

using namespace pebble;
using namespace pebble::shape;
using pebble::test::relative;
constexpr double pi = std::numbers::pi;

/// Volume of the lens shared by two spheres of radius r at distance d (d < 2r).
double lens(double r, double d) {
  return pi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12;
}

}  // namespace

TEST_CASE("one sphere: V = 4/3 pi r^3, I = 2/5 V r^2, exactly") {
  const axisymmetric_clump a("ball", {{0.3, 0.01}});
  CHECK(a.volume() == relative(4.0 / 3 * pi * 1e-6, 1e-14));
  CHECK(a.axial_inertia() == relative(0.4 * a.volume() * 1e-4, 1e-13));
  CHECK(a.transverse_inertia() == relative(0.4 * a.volume() * 1e-4, 1e-13));
  CHECK(a.centroid_offset() == doctest::Approx(0.3));
  CHECK(a.elements()[0].offset == doctest::Approx(0).scale(1e-2));
  const clump c("ball", {{{1, 2, 3}, 0.01}});
  CHECK(c.volume() == relative(4.0 / 3 * pi * 1e-6, 1e-14));
  CHECK(c.principal_inertia().x() == relative(0.4 * c.volume() * 1e-4, 1e-14));
  CHECK((c.centroid() - vec3(1, 2, 3)).norm() < 1e-15);
}

TEST_CASE("two touching equal spheres: twice one sphere, parallel axes") {
  const double r = 0.01;
  const axisymmetric_clump a("pair", {{0, r}, {2 * r, r}});
  const double v1 = 4.0 / 3 * pi * r * r * r;
  CHECK(a.volume() == relative(2 * v1, 1e-13));
  CHECK(a.axial_inertia() == relative(2 * 0.4 * v1 * r * r, 1e-13));
  CHECK(a.transverse_inertia() == relative(2 * (0.4 * v1 * r * r + v1 * r * r), 1e-13));
  const clump c("pair", {{{0, 0, 0}, r}, {{2 * r, 0, 0}, r}});
  CHECK(c.volume() == relative(2 * v1, 1e-4));
  CHECK(c.principal_inertia().x() == relative(2 * 0.4 * v1 * r * r, 1e-4));
  CHECK(c.principal_inertia().z() == relative(2 * (0.4 * v1 * r * r + v1 * r * r), 1e-4));
}

TEST_CASE("two overlapping equal spheres: the lens formula, and the inertia by hand") {
  // Centres at +-d/2 on z. Each half of the union is a sphere minus the cap cut off by the
  // plane z = 0. By hand, for the union: V = 2 V_s - V_lens; I_a and I_t from the exact profile
  // integral of the two spherical segments, written out here independently:
  //   rho^2 = r^2 - (z - d/2)^2 for z in [0, d/2 + r] (and mirrored),
  //   I_a = 2 int_0^{d/2+r} pi/2 rho^4 dz,  I_t = 2 int (pi/4 rho^4 + pi rho^2 z^2) dz.
  const double r = 0.01, d = 0.012, c = d / 2;
  const axisymmetric_clump a("lens", {{-c, r}, {c, r}});
  CHECK(a.volume() == relative(2 * 4.0 / 3 * pi * r * r * r - lens(r, d), 1e-12));
  // u = z - c in [-c, r]: int (r^2 - u^2)^2 du and int (r^2 - u^2)(u + c)^2 du in closed form.
  const auto f4 = [&](double u) {
    return r * r * r * r * u - 2 * r * r * u * u * u / 3 + u * u * u * u * u / 5;
  };
  const auto f2z2 = [&](double u) {
    // (r^2 - u^2)(u^2 + 2 c u + c^2) = r^2 c^2 + 2 r^2 c u + (r^2 - c^2) u^2 - 2 c u^3 - u^4
    return r * r * c * c * u + r * r * c * u * u + (r * r - c * c) * u * u * u / 3 -
           c * u * u * u * u / 2 - u * u * u * u * u / 5;
  };
  const double q = f4(r) - f4(-c), m2 = f2z2(r) - f2z2(-c);
  CHECK(a.axial_inertia() == relative(2 * pi / 2 * q, 1e-12));
  CHECK(a.transverse_inertia() == relative(2 * (pi / 4 * q + pi * m2), 1e-12));
  const clump g("lens", {{{0, 0, -c}, r}, {{0, 0, c}, r}});
  CHECK(g.volume() == relative(a.volume(), 1e-4));
  CHECK(g.principal_inertia().x() == relative(a.axial_inertia(), 1e-4));
  CHECK(g.principal_inertia().y() == relative(a.transverse_inertia(), 1e-4));
  CHECK(g.principal_inertia().z() == relative(a.transverse_inertia(), 1e-4));
  // Favier's sum counts the lens twice.
  const axisymmetric_clump f("lens", {{-c, r}, {c, r}},
                             axisymmetric_clump::mass_model::sum_of_spheres);
  CHECK(f.volume() == relative(2 * 4.0 / 3 * pi * r * r * r, 1e-14));
  CHECK(f.volume() - a.volume() == relative(lens(r, d), 1e-10));
}

TEST_CASE(
    "Favier's summed spheres for a general clump: a triangle by hand, an axis as the axial sum") {
  // Three equal spheres of radius r on an equilateral triangle of side s in the (x, y) plane,
  // overlapping pairwise (s < 2r) but with no region shared by all three (s / sqrt(3) > r):
  // V = 3 V_s, centroid at the triangle's centre, and by the parallel
  // axes, I_zz = 3 (2/5 V_s r^2 + V_s s^2 / 3), I_xx = I_yy = 3 (2/5 V_s r^2) + V_s s^2 / 2.
  const double r = 0.004, s = 0.0075, vs = 4.0 / 3 * pi * r * r * r;
  const vec3 shift(0.01, -0.02, 0.003);
  std::vector<element> triangle;
  for (int k = 0; k < 3; ++k) {
    const double angle = 2 * pi * k / 3;
    triangle.push_back({shift + s / std::sqrt(3.0) * vec3(std::cos(angle), std::sin(angle), 0), r});
  }
  const mass_properties m = summed_spheres(triangle);
  CHECK(m.volume == relative(3 * vs, 1e-14));
  CHECK((m.centroid - shift).norm() < 1e-15);
  CHECK(m.inertia(2, 2) == relative(3 * (0.4 * vs * r * r + vs * s * s / 3), 1e-13));
  CHECK(m.inertia(0, 0) == relative(1.2 * vs * r * r + vs * s * s / 2, 1e-13));
  CHECK(m.inertia(1, 1) == relative(m.inertia(0, 0), 1e-13));
  CHECK(std::abs(m.inertia(0, 1)) < 1e-12 * m.inertia(0, 0));
  // The union counts the overlaps once: the summed model over-counts by the three lenses.
  const clump exact("triangle", triangle), summed("triangle", triangle, m);
  CHECK(summed.volume() - exact.volume() == relative(3 * lens(r, s), 1e-4));

  // Elements on an axis: the same numbers as the axisymmetric clump's sum_of_spheres.
  const std::vector<axial_element> axial{{-0.004, 0.003}, {0.001, 0.004}, {0.005, 0.002}};
  std::vector<element> on_z;
  for (const auto& e : axial) on_z.push_back({{0, 0, e.offset}, e.radius});
  const axisymmetric_clump favier("chain", axial, axisymmetric_clump::mass_model::sum_of_spheres);
  const clump general("chain", on_z, summed_spheres(on_z));
  CHECK(general.volume() == relative(favier.volume(), 1e-14));
  CHECK(general.principal_inertia().x() == relative(favier.axial_inertia(), 1e-12));
  CHECK(general.principal_inertia().z() == relative(favier.transverse_inertia(), 1e-12));
}

TEST_CASE("a dense chain of spheres converges to the cylinder it fills") {
  // N equal spheres of radius R with centres spanning [-L/2 + R, L/2 - R]: the union tends to a
  // cylinder of length L - 2R with hemispherical caps (a capsule) as N grows.
  const double radius = 0.005, length = 0.04;
  const double core = length - 2 * radius,
               capsule = pi * radius * radius * core + 4.0 / 3 * pi * std::pow(radius, 3);
  // Capsule inertia about its axis: cylinder + sphere; transverse: cylinder + caps shifted.
  const double cyl_v = pi * radius * radius * core, ball_v = 4.0 / 3 * pi * std::pow(radius, 3);
  const double axial = 0.5 * cyl_v * radius * radius + 0.4 * ball_v * radius * radius;
  const double h = core / 2, cap_c = 3 * radius / 8;  // hemisphere centroid from its flat face
  const double transverse = cyl_v * (radius * radius / 4 + core * core / 12) +
                            ball_v * (0.4 * radius * radius) + ball_v * (h * h + 2 * h * cap_c);
  double previous_error = 1;
  for (int n : {4, 8, 16, 32, 64, 128}) {
    std::vector<axial_element> e;
    for (int k = 0; k < n; ++k) e.push_back({-h + 2 * h * k / (n - 1), radius});
    const axisymmetric_clump c("chain", e);
    const double error = std::abs(c.volume() - capsule) / capsule;
    CAPTURE(n);
    CHECK(error < previous_error);
    CHECK(c.axial_inertia() < axial);
    previous_error = error;
    if (n == 128) {
      CHECK(error < 1e-3);
      CHECK(c.axial_inertia() == relative(axial, 2e-3));
      CHECK(c.transverse_inertia() == relative(transverse, 2e-3));
    }
  }
}

TEST_CASE("the general integrator agrees with the exact axisymmetric one on axisymmetric layouts") {
  const std::vector<axial_element> layout{
      {0, 0.004}, {0.005, 0.006}, {0.011, 0.005}, {0.016, 0.003}};
  const axisymmetric_clump exact("taper", layout);
  // The same layout along a tilted axis.
  const vec3 axis = vec3(1, 2, 2).normalized();
  std::vector<element> e;
  for (const auto& a : layout) e.push_back({vec3(0.1, 0, 0) + a.offset * axis, a.radius});
  const clump general("taper", e);
  CHECK(general.error_estimate() < clump::default_tolerance);
  CHECK(general.volume() == relative(exact.volume(), 1e-4));
  // Axial moment is the smallest; the two transverse ones are equal.
  CHECK(general.principal_inertia().x() == relative(exact.axial_inertia(), 1e-4));
  CHECK(general.principal_inertia().y() == relative(exact.transverse_inertia(), 1e-4));
  CHECK(general.principal_inertia().z() == relative(exact.transverse_inertia(), 1e-4));
  const vec3 centroid = vec3(0.1, 0, 0) + exact.centroid_offset() * axis;
  CHECK((general.centroid() - centroid).norm() < 1e-4 * 0.016);
  // The body x axis (smallest moment) is the symmetry axis.
  CHECK(std::abs((general.frame() * vec3::UnitX()).dot(axis)) == relative(1, 1e-6));
}

TEST_CASE("moments equal within the integration error are made equal; distinct ones are kept") {
  // An equilateral tri-sphere clump is a symmetric top: the grid leaves its two in-plane moments
  // a few 1e-8 apart, below the error estimate, and they become one.
  const double side = 0.005, h = side * std::sqrt(3.0) / 2;
  const clump tri("tri", {{{0, 0, 0}, 0.005}, {{side, 0, 0}, 0.005}, {{side / 2, h, 0}, 0.005}});
  CHECK(tri.principal_inertia().x() == tri.principal_inertia().y());
  CHECK(tri.principal_inertia().z() > 1.3 * tri.principal_inertia().y());
  // Moved by 2 % of the side off the equilateral layout, the gap exceeds the error: kept.
  const clump bent("bent",
                   {{{0, 0, 0}, 0.005}, {{side, 0, 0}, 0.005}, {{side / 2, 1.02 * h, 0}, 0.005}});
  const vec3 i = bent.principal_inertia();
  CHECK(i.y() - i.x() > 10 * bent.error_estimate() * i.sum());
  // Supplied moments: equal to round-off (1e-12 of the trace) become equal, all three at once
  // when both gaps are; a gap of 1e-6 stays.
  const auto supplied = [](const vec3& moments) {
    return clump("s", {{vec3::Zero(), 0.01}},
                 mass_properties{1, vec3::Zero(), moments.asDiagonal()})
        .principal_inertia();
  };
  const vec3 near = supplied({1, 1 + 1e-13, 2});
  CHECK(near.x() == near.y());
  CHECK(near.x() == relative(1 + 0.5e-13, 1e-15));
  CHECK(near.z() == 2);
  const vec3 spherical = supplied({1, 1 + 1e-13, 1 - 1e-13});
  CHECK((spherical.x() == spherical.y() && spherical.y() == spherical.z()));
  const vec3 apart = supplied({1, 1 + 1e-6, 2});
  CHECK(apart.y() - apart.x() == relative(1e-6, 1e-6));
}

TEST_CASE("bad clumps are refused naming the type and the element") {
  const auto message = [](auto&& make) { return test::message_of(make); };
  CHECK(message([] { axisymmetric_clump("rod", {}); }) ==
        "axisymmetric_clump 'rod': no elements; it needs at least one");
  CHECK(message([] {
          axisymmetric_clump("rod", {{0, 0.01}, {0.01, 0}});
        })
            .find("axisymmetric_clump 'rod' element #1 radius = 0 is outside the allowed range (0, "
                  "inf)") == 0);
  CHECK(message([] {
          axisymmetric_clump("rod", {{0, 0.01}, {0.05, 0.01}});
        }).find("axisymmetric_clump 'rod': the elements leave a gap at offset") == 0);
  CHECK(message([] { clump("tri", {}); }) == "clump 'tri': no elements; it needs at least one");
  CHECK(message([] {
          clump("tri", {{{0, 0, 0}, 0.01}, {{0.01, 0, 0}, -1}});
        }).find("clump 'tri' element #1 radius = -1") == 0);
  CHECK(message([] {
          clump("tri", {{{0, 0, 0}, 0.01}, {{0.015, 0, 0}, 0.01}, {{0.1, 0, 0}, 0.01}});
        }).find("clump 'tri' element #2 is not connected") == 0);
  CHECK(message([] {
          clump("cad", {{{0, 0, 0}, 0.01}}, mass_properties{1e-6, vec3::Zero(), mat3::Zero()});
        }).find("clump 'cad': the inertia tensor is degenerate") == 0);
  CHECK(message([] {
          clump("tri", {{{0, 0, 0}, 0.01}, {{0.01, 0, 0}, 0.01}}, 0.0);
        }).find("clump 'tri' tolerance = 0") == 0);
}
