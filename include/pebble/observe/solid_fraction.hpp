#pragma once
// The solid fraction of a region by point sampling: the share of a regular grid of points in
// the region that lies inside some element sphere. It reads only the elements' positions and
// radii, so it measures the geometry whatever mass model the bodies carry (the packing
// measure of observe/packing.hpp counts whole bodies by mass / density, which with Favier's
// summed-sphere model is the summed volume). A body at a random place on a grid of spacing
// d/20 is counted to a few per mille of its volume, and the errors of many bodies average out:
// 2e-3 on 216 spheres at random places (tested).
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/detail/sphere_hash.hpp>
#include <pebble/insert/regions.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pebble {

struct point_fraction {
  std::size_t points = 0;  ///< grid points in the region
  std::size_t solid = 0;   ///< of them inside an element
  double fraction() const noexcept {
    return points ? static_cast<double>(solid) / static_cast<double>(points) : 0.0;
  }
};

/// The solid fraction of `region` (any insert/ region) on a grid of `spacing` [m] over its
/// bounding box, cell-centred (the spacing rounded so that whole cells fill the box); only the
/// points the region holds count.
template <class Simulation, class Region>
point_fraction solid_fraction_by_points(const Simulation& sim, Region region, double spacing) {
  region.prepare("solid_fraction_by_points: region");
  detail::require_positive("solid_fraction_by_points: spacing", spacing);
  const insert::box_region box = region.bounding_box();
  const vec3 extent = box.high - box.low;
  const double cells = (extent / spacing).prod();
  if (!(cells <= 1e9))
    throw invalid_parameter(detail::concat("solid_fraction_by_points: spacing = ", spacing,
                                           " m makes ", cells,
                                           " grid points; allowed at most 1e9"));
  const auto& x = sim.bodies().element_positions();
  const auto& r = sim.bodies().element_radii();
  double largest = 0;
  for (const double radius : r) largest = std::max(largest, radius);
  detail::sphere_hash elements(2 * std::max(largest, spacing));
  for (std::size_t e = 0; e < x.size(); ++e) elements.add(x[e], r[e]);
  const auto count = [&](int k) {
    return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(extent[k] / spacing)));
  };
  point_fraction f;
  const std::int64_t n[3] = {count(0), count(1), count(2)};
  const vec3 cell(extent.x() / static_cast<double>(n[0]), extent.y() / static_cast<double>(n[1]),
                  extent.z() / static_cast<double>(n[2]));
  for (std::int64_t i = 0; i < n[0]; ++i)
    for (std::int64_t j = 0; j < n[1]; ++j)
      for (std::int64_t k = 0; k < n[2]; ++k) {
        const vec3 p = box.low + (vec3(static_cast<double>(i), static_cast<double>(j),
                                       static_cast<double>(k)) +
                                  vec3::Constant(0.5))
                                     .cwiseProduct(cell);
        if (!region.holds(p, 0)) continue;
        ++f.points;
        f.solid += elements.overlaps(p, 0) ? 1 : 0;
      }
  return f;
}

}  // namespace pebble
