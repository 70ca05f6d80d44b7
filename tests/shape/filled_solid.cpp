// Clumps filling a solid (shape/generate/filled_solid.hpp) and the tapered ellipsoid they fill
// for seed-like grains (shape/generate/tapered_ellipsoid.hpp).
#include <pebble/shape/generate/filled_solid.hpp>
#include <pebble/shape/generate/tapered_ellipsoid.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <support/approx.hpp>
#include <support/errors.hpp>
#include <utility>
#include <vector>

namespace {

using namespace pebble;
namespace gen = pebble::shape::generate;

/// A corn-kernel-like solid: 11.5 mm long, about 8 mm wide and 5 mm thick, its crown (+x) wider.
constexpr gen::tapered_ellipsoid kernel{.a = 5.75e-3, .b = 3.8e-3, .c = 2.35e-3, .taper = 0.4};

}  // namespace

TEST_CASE("tapered ellipsoid: the volume formula against counting, the bounds hold the surface") {
  // Counting the centres of 200^3 cells inside: the error is of the order of the surface's
  // cells, about 1e-3 of the volume.
  const auto [low, high] = kernel.bounds();
  const int n = 200;
  const vec3 h = (high - low) / n;
  long inside = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        inside +=
            kernel.contains(low + vec3((i + 0.5) * h.x(), (j + 0.5) * h.y(), (k + 0.5) * h.z()));
  CHECK(static_cast<double>(inside) * h.prod() == test::relative(kernel.volume(), 3e-3));
  // Without taper, the ellipsoid's 4/3 pi a b c.
  const gen::tapered_ellipsoid plain{.a = 3, .b = 2, .c = 1};
  CHECK(plain.volume() == test::relative(4.0 / 3.0 * std::numbers::pi * 6, 1e-15));
  // Every surface point lies within the bounds, and the widest reach them to 1e-4.
  vec3 reach = vec3::Zero();
  int outside = 0;
  for (const vec3& p : kernel.surface_points(400, 64)) {
    outside += !(p.cwiseAbs().array() <= high.array() * (1 + 1e-12)).all();
    reach = reach.cwiseMax(p.cwiseAbs());
  }
  CHECK(outside == 0);
  CHECK(reach.y() == test::relative(high.y(), 1e-4));
  CHECK(reach.z() == test::relative(high.z(), 1e-4));
}

TEST_CASE("fill_solid: one element fills a sphere exactly") {
  const double r = 2e-3;
  const gen::filled_solid one =
      gen::fill_solid("ball", gen::tapered_ellipsoid{.a = r, .b = r, .c = r}, 1);
  REQUIRE(one.shape.elements().size() == 1);
  // The inscribed sphere about the grid point nearest the centre (h / 2 off it at most, h = 2 r
  // / 48) is short of r by that much; the offset makes up the rest.
  CHECK(one.shape.elements()[0].radius == test::relative(r, 1e-6));
  CHECK(one.offset < 0.05 * r);
  CHECK(std::abs(one.volume_error) < 1e-6);
  CHECK(one.largest_deviation < 0.05 * r);
}

TEST_CASE(
    "fill_solid: a seed-like solid, its volume matched and its surface nearer with more elements") {
  // The RMS distance between the surfaces, as a fraction of the thickness 2 c: the inscribed
  // spheres sit in the mid-plane, and with few of them the offset that restores the volume
  // makes the clump thicker than the solid.
  const std::vector<std::pair<int, double>> largest_rms{{5, 0.25}, {10, 0.12}, {20, 0.05}};
  double previous_rms = 1;
  for (const auto& [n, rms] : largest_rms) {
    CAPTURE(n);
    const gen::filled_solid f = gen::fill_solid("kernel", kernel, n);
    CHECK(f.shape.elements().size() == static_cast<std::size_t>(n));
    // The clump's integrated volume (tolerance 1e-5) against the solid's formula.
    CHECK(std::abs(f.volume_error) < 1e-4);
    CHECK(f.offset > 0);
    CHECK(f.covered_fraction > 0.5);
    CHECK(f.covered_fraction < 1);
    CHECK(f.rms_deviation < rms * 2 * kernel.c);
    CHECK(f.largest_deviation > f.rms_deviation);
    CHECK(f.rms_deviation < previous_rms);
    previous_rms = f.rms_deviation;
  }
}

TEST_CASE("fill_solid: bad input names the parameter") {
  CHECK(test::message_of([] {
          gen::fill_solid("k", kernel, 0);
        }).find("fill_solid 'k': elements = 0") != std::string::npos);
  CHECK(test::message_of([] {
          gen::fill_solid("k", kernel, 5, 8);
        }).find("fill_solid 'k': resolution = 8") != std::string::npos);
  CHECK(test::message_of([] {
          gen::tapered_ellipsoid bad = kernel;
          bad.taper = 1.5;
          bad.validate("kernel");
        }).find("kernel: taper = 1.5") != std::string::npos);
}
