#pragma once
// A solid for grains that are thicker at one end than at the other, such as a corn kernel (its
// crown at +x, its tip at -x): an ellipsoid of semi-axes a, b and c along x, y and z whose cross
// sections grow linearly along x, the semi-axes at x being b s(x) and c s(x) with
// s(x) = 1 + t x / a, |t| < 1:
//   (x / a)^2 + (y / (b s(x)))^2 + (z / (c s(x)))^2 <= 1.
// Its volume is pi a b c (4/3 + 4 t^2 / 15) (the integral of pi b c s^2 (1 - x^2/a^2) over x).
// Used with shape/generate/filled_solid.hpp.
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace pebble::shape::generate {

struct tapered_ellipsoid {
  double a = 0, b = 0, c = 0;  ///< semi-axes along x, y and z at x = 0 [m]
  double taper = 0;            ///< t: the cross sections are 1 + t times larger at x = a

  void validate(const std::string& where) const {
    pebble::detail::require_positive(where + ": a", a);
    pebble::detail::require_positive(where + ": b", b);
    pebble::detail::require_positive(where + ": c", c);
    pebble::detail::require_in_range(where + ": taper", taper, -1.0, pebble::detail::bound::open,
                                     1.0, pebble::detail::bound::open);
  }

  /// s(x), the cross section's scale at x.
  double section_scale(double x) const noexcept { return 1 + taper * x / a; }

  bool contains(const vec3& p) const noexcept {
    const double u = p.x() / a;
    if (!(u * u <= 1)) return false;
    const double s = section_scale(p.x());
    const double y = p.y() / (b * s), z = p.z() / (c * s);
    return u * u + y * y + z * z <= 1;
  }

  double volume() const noexcept {
    return std::numbers::pi * a * b * c * (4.0 / 3.0 + 4.0 * taper * taper / 15.0);
  }

  /// The corners of the smallest axis-aligned box holding the solid. The widest section is at
  /// u = x / a where d/du [(1 + t u) sqrt(1 - u^2)] = 0, 2 t u^2 + u - t = 0.
  std::pair<vec3, vec3> bounds() const noexcept {
    const double u = taper == 0 ? 0 : (std::sqrt(1 + 8 * taper * taper) - 1) / (4 * taper);
    const double widest = (1 + taper * u) * std::sqrt(1 - u * u);
    const vec3 half(a, b * widest, c * widest);
    return {-half, half};
  }

  /// Points on the surface: `rings` sections at x = -a cos(theta), theta spaced evenly in
  /// (0, pi), `around` points on each, and the two ends.
  std::vector<vec3> surface_points(int rings = 120, int around = 120) const {
    std::vector<vec3> points{vec3(-a, 0, 0), vec3(a, 0, 0)};
    for (int i = 0; i < rings; ++i) {
      const double theta = std::numbers::pi * (i + 0.5) / rings;
      const double x = -a * std::cos(theta), across = std::sin(theta) * section_scale(x);
      for (int j = 0; j < around; ++j) {
        const double phi = 2 * std::numbers::pi * j / around;
        points.emplace_back(x, b * across * std::cos(phi), c * across * std::sin(phi));
      }
    }
    return points;
  }
};

}  // namespace pebble::shape::generate
