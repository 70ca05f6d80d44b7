#pragma once
// Axisymmetric clumps inscribed in a solid of revolution (Favier et al. 1999): element centres on
// the axis, equally spaced between the two end elements, each element the largest sphere about
// its centre that stays inside the solid, so that it touches the surface. The end elements also
// touch the ends. Profiles for the paper's shapes, and the fidelity of the result: volume error
// and largest distance from the solid's surface to the clump's.
#include <pebble/core/error.hpp>
#include <pebble/shape/axisymmetric_clump.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace pebble::shape::generate {

/// The outline of a solid of revolution in a meridian plane: points (z, R) from one end of the
/// axis to the other, radius 0 at both ends (a point on the axis), straight segments between.
struct profile {
  std::vector<std::pair<double, double>> points;

  /// Volume of the solid, pi int R^2 dz over the straight segments (exact) [m^3].
  double volume() const {
    double v = 0;
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      const auto [z0, r0] = points[k];
      const auto [z1, r1] = points[k + 1];
      v += std::numbers::pi * (z1 - z0) * (r0 * r0 + r0 * r1 + r1 * r1) / 3;
    }
    return v;
  }
  /// Distance from the axis point z to the outline.
  double distance(double z) const {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      const auto [z0, r0] = points[k];
      const auto [z1, r1] = points[k + 1];
      const double dz = z1 - z0, dr = r1 - r0, length2 = dz * dz + dr * dr;
      const double t =
          length2 > 0 ? std::clamp(((z - z0) * dz + (0 - r0) * dr) / length2, 0.0, 1.0) : 0.0;
      best = std::min(best, std::hypot(z - (z0 + t * dz), r0 + t * dr));
    }
    return best;
  }
  double front() const { return points.front().first; }
  double back() const { return points.back().first; }

  /// Throws invalid_parameter naming `where` unless the outline is one: at least three finite
  /// points, z not decreasing, radii at least 0 and 0 at both ends, a volume above 0.
  void validate(const std::string& where) const {
    if (points.size() < 3)
      throw invalid_parameter(pebble::detail::concat(where, ": profile of ", points.size(),
                                                     " points; allowed range [3, inf)"));
    for (std::size_t k = 0; k < points.size(); ++k) {
      const std::string at = pebble::detail::concat(where, ": profile point #", k);
      pebble::detail::require_finite(at + " z", points[k].first);
      pebble::detail::require_non_negative(at + " radius", points[k].second);
      if (k > 0 && points[k].first < points[k - 1].first)
        throw invalid_parameter(
            pebble::detail::concat(at, " z = ", points[k].first, " is below the point before it (",
                                   points[k - 1].first, "); allowed range [previous z, inf)"));
    }
    if (points.front().second != 0 || points.back().second != 0)
      throw invalid_parameter(pebble::detail::concat(
          where, ": profile end radii ", points.front().second, " and ", points.back().second,
          "; both ends must lie on the axis (radius 0)"));
    pebble::detail::require_positive(where + ": profile volume", volume());
  }
};

/// Cylinder of diameter d and length k d (flat ends).
inline profile cylinder(double diameter, double aspect) {
  pebble::detail::require_positive("cylinder profile: diameter", diameter);
  pebble::detail::require_positive("cylinder profile: aspect", aspect);
  const double r = diameter / 2, l = aspect * diameter;
  return {{{0, 0}, {0, r}, {l, r}, {l, 0}}};
}

/// Spheroid with semi-axis a along the axis and b across it (prolate a > b, oblate a < b),
/// outlined by `segments` straight pieces.
inline profile spheroid(double a, double b, int segments = 720) {
  pebble::detail::require_positive("spheroid profile: a", a);
  pebble::detail::require_positive("spheroid profile: b", b);
  if (segments < 2)
    throw invalid_parameter(pebble::detail::concat("spheroid profile: segments = ", segments,
                                                   "; allowed range [2, inf)"));
  profile p;
  for (int k = 0; k <= segments; ++k) {
    const double t = std::numbers::pi * k / segments;
    p.points.emplace_back(a - a * std::cos(t), b * std::sin(t));
  }
  p.points.front().second = p.points.back().second = 0;
  return p;
}

/// Truncated cone (tapered cylinder) of length l from radius r0 to radius r1 (flat ends).
inline profile cone(double length, double r0, double r1) {
  pebble::detail::require_positive("cone profile: length", length);
  pebble::detail::require_positive("cone profile: r0", r0);
  pebble::detail::require_positive("cone profile: r1", r1);
  return {{{0, 0}, {0, r0}, {length, r1}, {length, 0}}};
}

namespace detail {

/// The centre of the end element: the farthest point from `end` (moving by `sign`) whose
/// inscribed sphere still reaches the end. Past it the surface, not the end, is the nearest
/// boundary point (at a flat end, once the centre is a radius away; at a smooth tip, at the
/// tip's radius of curvature). The outline of a smooth tip is a polygon, whose distance falls
/// short of the tip's by a part in 1e5, hence the tolerance; the centre is then moved back so
/// that the sphere touches the end.
inline double end_centre(const profile& p, double end, double sign, double limit) {
  double lo = 0, hi = std::abs(limit - end);
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (p.distance(end + sign * mid) >= mid * (1 - 1e-4))
      lo = mid;
    else
      hi = mid;
  }
  return end + sign * p.distance(end + sign * lo);
}

}  // namespace detail

/// Favier's inscribed multi-element particle with n elements.
inline axisymmetric_clump inscribe(std::string type_name, const profile& p, int n) {
  if (n < 1)
    throw invalid_parameter(pebble::detail::concat("inscribe '", type_name, "': n = ", n,
                                                   " elements; allowed range [1, inf)"));
  p.validate(pebble::detail::concat("inscribe '", type_name, "'"));
  const double middle = 0.5 * (p.front() + p.back());
  std::vector<axial_element> e;
  if (n == 1) {
    e.push_back({middle, p.distance(middle)});
  } else {
    const double first = detail::end_centre(p, p.front(), +1, middle);
    const double last = detail::end_centre(p, p.back(), -1, middle);
    for (int k = 0; k < n; ++k) {
      const double z = first + (last - first) * k / (n - 1);
      e.push_back({z, p.distance(z)});
    }
  }
  return axisymmetric_clump(std::move(type_name), std::move(e));
}

/// Two equal spheres of diameter d whose union is k d long (Favier's two-element particle), k in
/// [1, 2] (1: one sphere, 2: two touching).
inline axisymmetric_clump pair(std::string type_name, double diameter, double aspect) {
  const std::string where = "pair '" + type_name + "'";
  pebble::detail::require_positive(where + ": diameter", diameter);
  pebble::detail::require_in_range(where + ": aspect", aspect, 1, pebble::detail::bound::closed, 2,
                                   pebble::detail::bound::closed);
  const double r = diameter / 2;
  return axisymmetric_clump(std::move(type_name), {{0, r}, {(aspect - 1) * diameter, r}});
}

struct fidelity {
  double volume_error;       ///< (V_clump - V_solid) / V_solid
  double surface_deviation;  ///< largest distance from the solid's surface to the clump's [m]
};

/// How well a clump, placed with its input offsets, fills the solid of profile p.
inline fidelity measure(const axisymmetric_clump& c, const profile& p,
                        int samples_per_segment = 200) {
  fidelity f{c.volume() / p.volume() - 1, 0};
  for (std::size_t k = 0; k + 1 < p.points.size(); ++k)
    for (int s = 0; s <= samples_per_segment; ++s) {
      const double t = static_cast<double>(s) / samples_per_segment;
      const double z = p.points[k].first + t * (p.points[k + 1].first - p.points[k].first);
      const double r = p.points[k].second + t * (p.points[k + 1].second - p.points[k].second);
      double gap = std::numeric_limits<double>::infinity();  // to the nearest element surface
      for (const auto& e : c.elements())
        gap = std::min(gap, std::hypot(z - (e.offset + c.centroid_offset()), r) - e.radius);
      f.surface_deviation = std::max(f.surface_deviation, gap);
    }
  return f;
}

}  // namespace pebble::shape::generate
