#pragma once
// Clumps of two or three equal spheres fitted to a volume and a surface area: the way to rebuild
// the tri-sphere particles of Santos et al., whose shapes are drawn only in figures but whose
// volumes and areas are tabulated (docs/physics/clumps.md, "Generators"). The area and volume of
// such a clump scale as r^2 and r^3 at a fixed spacing ratio s/r, so the sphericity pi^(1/3)
// (6V)^(2/3) / A fixes s/r (found by bisection, the sphericity falling as the spheres separate) and
// the volume then fixes r. Volumes and areas of the unions are integrated numerically
// (shape/detail/union_integration.hpp).
#include <pebble/core/error.hpp>
#include <pebble/shape/clump.hpp>
#include <pebble/shape/detail/union_integration.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace pebble::shape::generate {

enum class arrangement {
  pair,      ///< two spheres
  triangle,  ///< three spheres on an equilateral triangle
  line       ///< three spheres on a line
};

/// Element spheres of radius r with neighbour spacing s.
inline std::vector<element> arranged(arrangement a, double r, double s) {
  switch (a) {
    case arrangement::pair:
      return {{{0, 0, 0}, r}, {{s, 0, 0}, r}};
    case arrangement::triangle:
      return {{{0, 0, 0}, r}, {{s, 0, 0}, r}, {{s / 2, s * std::sqrt(3.0) / 2, 0}, r}};
    case arrangement::line:
      return {{{-s, 0, 0}, r}, {{0, 0, 0}, r}, {{s, 0, 0}, r}};
  }
  return {};
}

/// pi^(1/3) (6 V)^(2/3) / A: 1 for a sphere, less for anything else.
inline double sphericity(double volume, double area) {
  return std::cbrt(std::numbers::pi) * std::pow(6 * volume, 2.0 / 3.0) / area;
}

struct volume_and_area {
  double volume, area;
};

inline volume_and_area measure_union(const std::vector<element>& e, double tolerance = 1e-6) {
  return {detail::integrate_union(e, tolerance).mass.volume,
          detail::union_surface_area(e, tolerance)};
}

/// The clump of arrangement `a` with the given volume [m^3] and surface area [m^2].
inline clump fit_equal_spheres(std::string type_name, arrangement a, double volume, double area) {
  const std::string where = "fit_equal_spheres '" + type_name + "'";
  pebble::detail::require_positive(where + " volume", volume);
  pebble::detail::require_positive(where + " area", area);
  const double target = sphericity(volume, area);
  // A tolerance of 1e-4 on the integration's last change leaves errors near 1e-6 (the estimate
  // is conservative), enough to place the ratio.
  const auto at = [&](double ratio) {
    const auto m = measure_union(arranged(a, 1, ratio), 1e-4);
    return sphericity(m.volume, m.area);
  };
  // From coincident spheres (s = 0, a sphere) to touching ones (s = 2r).
  double lo = 0, hi = 2, s_lo = 1, s_hi = at(2);
  if (!(target <= s_lo && target >= s_hi))
    throw invalid_parameter(pebble::detail::concat(where, ": sphericity ", target,
                                                   " of the volume and area is outside the range [",
                                                   s_hi, ", 1] this arrangement can reach"));
  // Regula falsi with the Illinois modification: a handful of integrations.
  int side = 0;
  for (int it = 0; it < 60 && hi - lo > 1e-7; ++it) {
    const double mid = lo + (s_lo - target) * (hi - lo) / (s_lo - s_hi);
    const double s_mid = at(mid);
    if (s_mid > target) {
      lo = mid;
      s_lo = s_mid;
      if (side == -1) s_hi = target + 0.5 * (s_hi - target);
      side = -1;
    } else {
      hi = mid;
      s_hi = s_mid;
      if (side == +1) s_lo = target + 0.5 * (s_lo - target);
      side = +1;
    }
    if (std::abs(s_mid - target) < 1e-7) lo = hi = mid;
  }
  const double ratio = 0.5 * (lo + hi);
  const double unit = measure_union(arranged(a, 1, ratio), 1e-4).volume;
  const double r = std::cbrt(volume / unit);
  return clump(std::move(type_name), arranged(a, r, ratio * r));
}

/// Santos et al., Table 2: the sphere and three multi-sphere particles, by their volumes
/// (190.85, 260.92, 260.42 mm^3) and surface areas (169.65, 214.79, 243.96 mm^2). The first
/// fits two spheres of 6 mm diameter 3 mm apart to the tabulated digits; the others are taken as
/// three equal spheres on a triangle (sphericity 0.92) and on a line (0.81).
inline clump santos_particle(int k) {
  constexpr double mm3 = 1e-9, mm2 = 1e-6;
  switch (k) {
    case 1:
      return fit_equal_spheres("santos-1", arrangement::pair, 190.85 * mm3, 169.65 * mm2);
    case 2:
      return fit_equal_spheres("santos-2", arrangement::triangle, 260.92 * mm3, 214.79 * mm2);
    case 3:
      return fit_equal_spheres("santos-3", arrangement::line, 260.42 * mm3, 243.96 * mm2);
    default:
      throw invalid_parameter(pebble::detail::concat("santos_particle: k = ", k,
                                                     " is outside the allowed range [1, 3]"));
  }
}

}  // namespace pebble::shape::generate
