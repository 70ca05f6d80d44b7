#pragma once
// Packing fraction of a bed of spheres in a box, by centre counting in a core region clear of
// the walls and of the free surface.
#include <pebble/core/particle_id.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace pebble {

struct core_packing {
  double fraction = 0;  ///< phi in the core region
  double surface = 0;   ///< height of the free surface used (95th percentile of centres) [m]
};

/// phi = (sum of the volumes of the spheres whose centres lie inside the core) / core volume.
/// The bed stands on z = 0 between side walls at 0 and `width` in x and y; the core keeps
/// `margin` from the floor and the side walls, and from the free surface, taken as the 95th
/// percentile of the centre heights. Centre counting is unbiased for a core much larger than a
/// sphere; its scatter falls as the core holds more spheres.
template <class Simulation>
core_packing core_packing_fraction(const Simulation& sim, double width, double margin) {
  std::vector<double> heights;
  for (const particle_id p : sim.particles()) heights.push_back(sim.position(p).z());
  std::sort(heights.begin(), heights.end());
  const double surface = heights[heights.size() * 95 / 100];
  double solid = 0;
  for (const particle_id p : sim.particles()) {
    const auto& x = sim.position(p);
    if (x.x() > margin && x.x() < width - margin && x.y() > margin && x.y() < width - margin &&
        x.z() > margin && x.z() < surface - margin)
      solid += 4.0 / 3.0 * std::numbers::pi * std::pow(sim.radius(p), 3);
  }
  const double core = (width - 2 * margin) * (width - 2 * margin) * (surface - 2 * margin);
  return {core > 0 ? solid / core : 0.0, surface};
}

}  // namespace pebble
