#pragma once
// Time-step estimates over a scene: the smallest Rayleigh time of its element spheres and the
// shortest undamped Hertz contact its pairs can form (docs/physics/time_step.md). Free functions
// of the bodies, the materials and the walls; they change nothing.
#include <pebble/core/effective_moduli.hpp>
#include <pebble/core/error.hpp>
#include <pebble/core/materials.hpp>
#include <pebble/core/time_step.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace pebble::detail {

/// Smallest Rayleigh time over all element spheres [s]; the bodies must not be empty.
template <class Bodies>
double smallest_rayleigh_time(const Bodies& bodies, const materials& mats) {
  const auto& r = bodies.element_radii();
  double t = infinity;
  for (std::uint32_t e = 0; e < r.size(); ++e)
    t = std::min(t, rayleigh_time(mats[material_id{bodies.material[bodies.body_of(e)]}], r[e]));
  return t;
}

/// Shortest undamped Hertz contact time at approach speed `speed` over the pairs the scene can
/// form: the smallest element of each material against each other one and against each wall,
/// with the masses of the elements' bodies [s].
template <class Bodies, class Walls>
double shortest_hertz_contact(const Bodies& bodies, const materials& mats, const Walls& walls,
                              double speed) {
  constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  const auto young = [&](std::uint32_t a, std::uint32_t b) {
    return effective_young(mats[material_id{a}], mats[material_id{b}]);
  };
  const auto& radius = bodies.element_radii();
  std::vector<std::uint32_t> smallest(mats.size(), none);  // element per material
  for (std::uint32_t e = 0; e < radius.size(); ++e) {
    std::uint32_t& s = smallest[bodies.material[bodies.body_of(e)]];
    if (s == none || radius[e] < radius[s]) s = e;
  }
  double t = infinity;
  for (std::uint32_t a = 0; a < mats.size(); ++a) {
    const std::uint32_t i = smallest[a];
    if (i == none) continue;
    const double mi = bodies.mass(bodies.body_of(i));
    for (std::uint32_t b = 0; b < mats.size(); ++b) {
      const std::uint32_t j = smallest[b];
      if (j == none) continue;
      const double mj = bodies.mass(bodies.body_of(j));
      const double r = radius[i] * radius[j] / (radius[i] + radius[j]);
      t = std::min(t,
                   undamped_hertz_impact(young(a, b), r, mi * mj / (mi + mj), speed).contact_time);
    }
    walls.for_each_set([&](const auto& set) {
      for (std::uint32_t wm : set.material)
        t = std::min(t, undamped_hertz_impact(young(a, wm), radius[i], mi, speed).contact_time);
    });
  }
  return t;
}

}  // namespace pebble::detail
