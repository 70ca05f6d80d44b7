#pragma once
// Clumps of n spheres of various sizes filling a solid, the way a scanned grain is turned into
// overlapping spheres (Favier et al. 1999; Price et al. 2007 fit such clumps to a scan's mesh).
//  1. Cover: the solid is sampled by a grid of interior points. Each new element is the
//     inscribed sphere (its radius the distance to the solid's surface) about the interior point
//     whose sphere covers the most sample points not yet covered: a greedy maximum cover, made
//     lazy (a candidate's gain only falls as elements are added, so only the best is recounted).
//  2. Offset: inscribed spheres leave the solid's corners out, so every radius then grows by one
//     offset, found by bisection, until the union's volume equals the solid's.
// The result states its fidelity: the volume error (the clump's integrated volume against the
// solid's) and how far the union's surface lies from the solid's, sampled at the solid's surface
// points: where the union falls short of a point, the point's distance to it; where the union
// overhangs it, the point's depth in the element holding it most deeply (a lower bound on the
// overhang).
//
// A Solid has validate(where), contains(vec3), volume(), bounds() (the corners of a box holding
// it) and surface_points(); shape/generate/tapered_ellipsoid.hpp is one.
#include <pebble/core/error.hpp>
#include <pebble/shape/clump.hpp>
#include <pebble/shape/detail/union_integration.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace pebble::shape::generate {

struct filled_solid {
  clump shape;
  double covered_fraction;   ///< of the solid's sample points inside the inscribed spheres
  double offset;             ///< added to every inscribed radius [m]
  double volume_error;       ///< the clump's volume over the solid's, minus 1
  double rms_deviation;      ///< RMS distance from the solid's surface to the union's [m]
  double largest_deviation;  ///< the largest such distance, either way [m]
};

namespace detail {

/// The sample points: the centres of the cubes of side h filling the box [low, high] from
/// `low` that lie inside the solid.
template <class Solid>
std::vector<vec3> interior_points(const Solid& solid, const vec3& low, const vec3& high, double h) {
  std::vector<vec3> inside;
  for (double x = low.x() + h / 2; x < high.x(); x += h)
    for (double y = low.y() + h / 2; y < high.y(); y += h)
      for (double z = low.z() + h / 2; z < high.z(); z += h)
        if (solid.contains({x, y, z})) inside.emplace_back(x, y, z);
  return inside;
}

/// Distance from p to the nearest of the surface points (an upper bound on the distance to the
/// surface, close for points much farther from it than the points' spacing).
inline double distance_to(const std::vector<vec3>& surface, const vec3& p) {
  double d2 = std::numeric_limits<double>::infinity();
  for (const vec3& s : surface) d2 = std::min(d2, (s - p).squaredNorm());
  return std::sqrt(d2);
}

inline std::vector<element> offset_by(std::vector<element> e, double offset) {
  for (auto& s : e) s.radius += offset;
  return e;
}

}  // namespace detail

/// The clump of `n` elements (in [1, 64]) filling `solid`, sampled `resolution` points (in
/// [16, 256]) along its longest side; candidate centres are every second sample in each
/// direction. Throws invalid_parameter when the resolution cannot tell n elements apart.
template <class Solid>
filled_solid fill_solid(std::string type_name, const Solid& solid, int n, int resolution = 48) {
  const std::string where = "fill_solid '" + type_name + "'";
  pebble::detail::require_in_range(where + ": elements", n, 1, pebble::detail::bound::closed, 64,
                                   pebble::detail::bound::closed);
  pebble::detail::require_in_range(where + ": resolution", resolution, 16,
                                   pebble::detail::bound::closed, 256,
                                   pebble::detail::bound::closed);
  solid.validate(where);
  const auto [origin, corner] = solid.bounds();
  const double h = (corner - origin).maxCoeff() / resolution;  // the samples' spacing
  const std::vector<vec3> samples = detail::interior_points(solid, origin, corner, h);
  const std::vector<vec3> surface = solid.surface_points();

  // Candidates: every second sample point along each axis of the grid.
  struct candidate {
    vec3 centre;
    double radius;
  };
  std::vector<candidate> candidates;
  for (const vec3& p : samples) {
    const vec3 index = (p - origin) / h;
    const auto even = [](double u) { return static_cast<long>(std::floor(u)) % 2 == 0; };
    if (even(index.x()) && even(index.y()) && even(index.z()))
      candidates.push_back({p, detail::distance_to(surface, p)});
  }
  std::vector<char> covered(samples.size(), 0);
  const auto gain = [&](const candidate& c) {
    std::size_t count = 0;
    const double r2 = c.radius * c.radius;
    for (std::size_t k = 0; k < samples.size(); ++k)
      count += !covered[k] && (samples[k] - c.centre).squaredNorm() <= r2;
    return count;
  };
  std::priority_queue<std::pair<std::size_t, std::size_t>> best;  // (gain bound, candidate)
  for (std::size_t k = 0; k < candidates.size(); ++k) best.emplace(gain(candidates[k]), k);

  std::vector<element> elements;
  while (static_cast<int>(elements.size()) < n) {
    const auto [bound, k] = best.top();
    best.pop();
    const std::size_t now = gain(candidates[k]);
    if (!best.empty() && now < best.top().first) {
      best.emplace(now, k);  // no longer the best: recounted, back in line
      continue;
    }
    if (now == 0)
      throw invalid_parameter(pebble::detail::concat(
          where, ": resolution = ", resolution, " covers the solid with ", elements.size(),
          " elements, fewer than the ", n, " asked for; allowed: a finer resolution"));
    const candidate& c = candidates[k];
    elements.push_back({c.centre, c.radius});
    for (std::size_t s = 0; s < samples.size(); ++s)
      if ((samples[s] - c.centre).squaredNorm() <= c.radius * c.radius) covered[s] = 1;
  }
  const double covered_fraction =
      static_cast<double>(std::count(covered.begin(), covered.end(), 1)) /
      static_cast<double>(samples.size());

  // The offset that gives the union the solid's volume, which grows with it smoothly: bracketed,
  // then Illinois regula falsi to 1e-6 of the volume, integrated at a fixed 512 x 512 columns
  // (the clump's own integration, to its tolerance, then gives the volume error stated).
  const double target = solid.volume();
  const auto excess = [&](double offset) {
    double v;
    vec3 first;
    mat3 second;
    shape::detail::union_moments(detail::offset_by(elements, offset), 512, v, first, second);
    return v / target - 1;
  };
  double low = 0, high = h, f_low = excess(low), f_high = excess(high);
  while (f_high < 0) low = high, f_low = f_high, high *= 2, f_high = excess(high);
  double offset = high;
  for (int it = 0, side = 0; it < 60; ++it) {
    offset = (low * f_high - high * f_low) / (f_high - f_low);
    const double f = excess(offset);
    if (f < 0) {
      low = offset, f_low = f;
      if (side == -1) f_high /= 2;  // the same end twice: halve the other's weight (Illinois)
      side = -1;
    } else {
      high = offset, f_high = f;
      if (side == 1) f_low /= 2;
      side = 1;
    }
    if (std::abs(f) <= 1e-6) break;
  }
  std::vector<element> grown = detail::offset_by(elements, offset);

  double squares = 0, largest = 0;
  for (const vec3& p : surface) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& e : grown) d = std::min(d, (p - e.centre).norm() - e.radius);
    squares += d * d;
    largest = std::max(largest, std::abs(d));
  }
  clump shape(std::move(type_name), std::move(grown));
  const double volume_error = shape.volume() / target - 1;
  return {std::move(shape),
          covered_fraction,
          offset,
          volume_error,
          std::sqrt(squares / static_cast<double>(surface.size())),
          largest};
}

}  // namespace pebble::shape::generate
