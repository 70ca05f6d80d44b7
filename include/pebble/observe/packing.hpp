#pragma once
// Packing fraction and void ratio of any shape's bodies in a region. A body wholly inside the
// region counts with its whole volume (a sphere's, or a clump's exact union); a body the region
// cuts counts with the share of a fixed quadrature lattice of its union that lies inside (lattice
// points of 16 per diameter in every element, each point counted once per body), so a body half
// inside counts half; a thin slice is resolved to a lattice layer (a cap 0.3 r deep to 2 % of the
// body's volume), and over the many bodies a region cuts such errors average out (2e-3 on a
// lattice cut into eighths, tested). The solid fraction by point sampling, geometric whatever
// the mass model, is observe/solid_fraction.hpp. The core fraction
// of a bed in a box, by centre counting, is kept for the pour benchmarks.
#include <pebble/core/particle_id.hpp>
#include <pebble/core/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace pebble {

/// Volume of particle p [m^3]: its mass over its material's density.
template <class Simulation>
double body_volume(const Simulation& sim, particle_id p) {
  return sim.mass(p) / sim.material_registry()[sim.material_of(p)].density;
}

struct packing_measure {
  double solid_volume = 0;   ///< of the bodies inside the region [m^3]
  double region_volume = 0;  ///< [m^3]
  std::size_t bodies = 0;    ///< bodies wholly or partly inside
  /// phi = V_solids / V_region
  double fraction() const noexcept { return solid_volume / region_volume; }
  /// e = V_voids / V_solids = 1 / phi - 1 (the soil mechanics' void ratio).
  double void_ratio() const noexcept { return region_volume / solid_volume - 1; }
};

namespace packing_detail {

/// Points of the unit ball on a cubic lattice of 16 per diameter, offset by half a spacing.
inline const std::vector<vec3>& unit_ball_lattice() {
  static const std::vector<vec3> points = [] {
    std::vector<vec3> out;
    constexpr int n = 16;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          const vec3 p = (vec3(i, j, k) + vec3::Constant(0.5)) * (2.0 / n) - vec3::Ones();
          if (p.squaredNorm() <= 1) out.push_back(p);
        }
    return out;
  }();
  return points;
}

}  // namespace packing_detail

/// Solids of `sim` in `region` (a value of insert/regions.hpp, or anything with prepare, volume
/// and holds(x, r)); see the header comment.
template <class Simulation, class Region>
packing_measure packing_in(const Simulation& sim, Region region) {
  region.prepare("packing_in: region");
  packing_measure m;
  m.region_volume = region.volume();
  const auto& b = sim.bodies();
  const auto& x = b.element_positions();
  const auto& r = b.element_radii();
  const auto& lattice = packing_detail::unit_ball_lattice();
  for (const particle_id p : sim.particles()) {
    const std::uint32_t slot = sim.slot_of(p), first = b.first_element(slot),
                        last = b.first_element(slot + 1);
    bool whole = true;
    for (std::uint32_t e = first; e < last; ++e) whole = whole && region.holds(x[e], r[e]);
    if (whole) {
      m.solid_volume += body_volume(sim, p);
      ++m.bodies;
      continue;
    }
    std::size_t inside = 0, total = 0;
    for (std::uint32_t e = first; e < last; ++e)
      for (const vec3& u : lattice) {
        const vec3 point = x[e] + r[e] * u;
        bool earlier = false;  // counted with an earlier element of the body
        for (std::uint32_t f = first; f < e && !earlier; ++f)
          earlier = (point - x[f]).squaredNorm() <= r[f] * r[f];
        if (earlier) continue;
        ++total;
        inside += region.holds(point, 0) ? 1 : 0;
      }
    if (inside == 0) continue;
    m.solid_volume +=
        body_volume(sim, p) * static_cast<double>(inside) / static_cast<double>(total);
    ++m.bodies;
  }
  return m;
}

struct core_packing {
  double fraction = 0;  ///< phi in the core region
  double surface = 0;   ///< height of the free surface used (95th percentile of centres) [m]
};

/// phi = (sum of the volumes of the bodies whose centres lie inside the core) / core volume.
/// The bed stands on z = 0 between side walls at 0 and `width` in x and y; the core keeps
/// `margin` from the floor and the side walls, and from the free surface, taken as the 95th
/// percentile of the centre heights. Centre counting is unbiased for a core much larger than a
/// body; its scatter falls as the core holds more bodies.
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
      solid += body_volume(sim, p);
  }
  const double core = (width - 2 * margin) * (width - 2 * margin) * (surface - 2 * margin);
  return {core > 0 ? solid / core : 0.0, surface};
}

}  // namespace pebble
