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

/// The spacing ratio s/r at which arrangement `a` of equal spheres has the given sphericity.
inline double spacing_for_sphericity(arrangement a, double target, const std::string& where) {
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
                                                   " is outside the range [", s_hi,
                                                   ", 1] this arrangement can reach"));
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
  return 0.5 * (lo + hi);
}

/// Diameter of the smallest sphere holding arrangement `a` of spheres of radius r at spacing s.
inline double enclosing_diameter(arrangement a, double r, double s) {
  switch (a) {
    case arrangement::pair:
      return s + 2 * r;
    case arrangement::triangle:
      return 2 * (s / std::sqrt(3.0) + r);  // the circumcircle of the centres
    case arrangement::line:
      return 2 * (s + r);
  }
  return 0;
}

/// The clump of arrangement `a` with the given volume [m^3] and surface area [m^2].
inline clump fit_equal_spheres(std::string type_name, arrangement a, double volume, double area) {
  const std::string where = "fit_equal_spheres '" + type_name + "'";
  pebble::detail::require_positive(where + " volume", volume);
  pebble::detail::require_positive(where + " area", area);
  const double ratio = spacing_for_sphericity(a, sphericity(volume, area), where);
  const double unit = measure_union(arranged(a, 1, ratio), 1e-4).volume;
  const double r = std::cbrt(volume / unit);
  return clump(std::move(type_name), arranged(a, r, ratio * r));
}

/// The clump of arrangement `a` with the given sphericity that just fits a sphere of
/// `diameter` [m] (its elements touch it).
inline clump fit_in_sphere(std::string type_name, arrangement a, double target_sphericity,
                           double diameter) {
  const std::string where = "fit_in_sphere '" + type_name + "'";
  pebble::detail::require_in_range(where + " sphericity", target_sphericity, 0,
                                   pebble::detail::bound::open, 1, pebble::detail::bound::closed);
  pebble::detail::require_positive(where + " diameter", diameter);
  const double ratio = spacing_for_sphericity(a, target_sphericity, where);
  const double r = diameter / enclosing_diameter(a, 1, ratio);
  return clump(std::move(type_name), arranged(a, r, ratio * r));
}

/// Santos et al., Table 2, numbered as the paper numbers them: Shape 1 is the 10 mm glass
/// sphere (a one-element clump here), Shapes 2 to 4 its multi-sphere particles, all inside the
/// 10 mm sphere the paper circumscribes them in (docs/physics/clumps.md, "Generators"):
/// - Shape 2: two spheres fitted to V = 190.85 mm^3 and A = 169.65 mm^2, which gives two 6 mm
///   spheres 3 mm apart to every tabulated digit (9 mm long);
/// - Shape 3: three equal spheres on a triangle fitted to V = 260.92 mm^3, A = 214.79 mm^2
///   (9.77 mm across);
/// - Shape 4: three equal spheres on a triangle with the tabulated sphericity 0.808, touching the
///   10 mm sphere. No union of three spheres inside 10 mm has Table 2's volume at that
///   sphericity, so this one keeps the sphericity and the 10 mm and has less volume than the
///   table's 260.42 mm^3 (the docs give the numbers).
inline clump santos_particle(int k) {
  constexpr double mm = 1e-3, mm3 = 1e-9, mm2 = 1e-6;
  switch (k) {
    case 1:
      return clump("santos-shape-1", {{{0, 0, 0}, 5 * mm}});
    case 2:
      return fit_equal_spheres("santos-shape-2", arrangement::pair, 190.85 * mm3, 169.65 * mm2);
    case 3:
      return fit_equal_spheres("santos-shape-3", arrangement::triangle, 260.92 * mm3, 214.79 * mm2);
    case 4:
      return fit_in_sphere("santos-shape-4", arrangement::triangle,
                           sphericity(260.42 * mm3, 243.96 * mm2), 10 * mm);
    default:
      throw invalid_parameter(pebble::detail::concat("santos_particle: k = ", k,
                                                     " is outside the allowed range [1, 4]"));
  }
}

}  // namespace pebble::shape::generate
