#pragma once
// The rotary batch seed coater of the seed-coater paper (a SATEC ML2000): a stationary steel
// cylinder 0.3 m across and 0.21 m high, its base turning at 300 rpm (counterclockwise seen from
// above, the paper's positive tangential direction), and two vertical baffles at 45 degrees to
// the radius with 15 mm between each and the wall.
//
// What the paper does not give, chosen here:
// - The baffles' orientation: each runs from 15 mm off the wall inwards and downstream, so that
//   seeds carried round along the wall meet its face and are turned inwards. This is the
//   orientation the paper's velocities after the baffle say (inward, -0.55 m/s, and onward,
//   0.39 m/s, both at once).
// - Their length, 80 mm (the inner end 97 mm from the axis, past the ring the seeds form against
//   the wall), and height, from 15 mm above the base (two seeds) to 145 mm: the bottom layer the
//   base drags passes beneath and the baffles turn over the bed above it. Baffles reaching
//   down to 5 mm jam the bed of spheres with rolling friction 0.1: the 15 mm gap at the wall
//   clogs, the baffles hold the ring of seeds, and the base slides beneath a bed at rest
//   (docs/studies/seed_coater.md).
// - The two 50 mm measurement cubes (the paper's Figure 3 is not available): both centred 110 mm
//   from the axis (85 to 135 mm, clear of the wall's 15 mm gap) and on the base (0 to 50 mm up,
//   the bed's depth), the one "after" downstream of the baffle's inner end and the one "before"
//   upstream of its outer end, each turned 30 mm of arc (at 110 mm) from that end's azimuth:
//   clear of the baffle by 1 mm after it and 11 mm before it.
#include <pebble/insert/regions.hpp>
#include <pebble/observe/boxes_about_axis.hpp>
#include <pebble/pebble.hpp>

#include <array>
#include <cmath>
#include <numbers>

namespace study {

struct coater_vessel {
  double radius = 0.15, height = 0.21;
  double base_rpm = 300;
  double baffle_angle = std::numbers::pi / 4;  ///< to the radius [rad]
  double clearance = 0.015;                    ///< between a baffle and the wall [m]
  double baffle_length = 0.08, baffle_bottom = 0.015, baffle_top = 0.145;
  double cell = 0.05;  ///< the measurement cubes' edge [m]
  double cell_radius = 0.11;
  double cell_gap = 0.005;  ///< between a cube and the baffle, along the tangent [m]

  /// The baffle k (0 or 1, at azimuths 0 and pi) from its outer end to its inner end.
  std::array<pebble::vec3, 2> baffle_ends(int k) const {
    const double azimuth = std::numbers::pi * k;
    const pebble::vec3 radial(std::cos(azimuth), std::sin(azimuth), 0);
    const pebble::vec3 ahead(-radial.y(), radial.x(), 0);  // the base's motion at the baffle
    const pebble::vec3 along = -std::cos(baffle_angle) * radial + std::sin(baffle_angle) * ahead;
    const pebble::vec3 outer = (radius - clearance) * radial;
    return {outer, outer + baffle_length * along};
  }

  /// The wall, the turning base (wall_id<disc> 0) and the baffles, all of material `steel`.
  template <class Simulation>
  void add_walls(Simulation& sim, pebble::material_id steel) const {
    namespace wall = pebble::wall;
    sim.add_wall(wall::cylinder{.axis = {0, 0, 1}, .radius = radius, .length = height}, steel);
    sim.add_wall(wall::disc{.radius = radius, .spin = wall::rpm(base_rpm)}, steel);
    for (int k = 0; k < 2; ++k) {
      const auto [outer, inner] = baffle_ends(k);
      sim.add_wall(wall::rectangle{.centre = 0.5 * (outer + inner) +
                                             pebble::vec3(0, 0, 0.5 * (baffle_bottom + baffle_top)),
                                   .direction_u = (inner - outer).normalized(),
                                   .direction_v = {0, 0, 1},
                                   .half_length_u = 0.5 * baffle_length,
                                   .half_length_v = 0.5 * (baffle_top - baffle_bottom)},
                   steel);
    }
  }

  /// The cubes after and before baffle 0, in that order.
  pebble::boxes_about_axis cells() const {
    const auto [outer, inner] = baffle_ends(0);
    const double shift = (0.5 * cell + cell_gap) / cell_radius;  // a half cube and the gap
    const double after = std::atan2(inner.y(), inner.x()) + shift,
                 before = std::atan2(outer.y(), outer.x()) - shift;
    const pebble::vec3 cube(cell, cell, cell);
    return {
        .boxes = {{cell_radius, after, 0.5 * cell, cube}, {cell_radius, before, 0.5 * cell, cube}}};
  }

  /// Where the seeds are poured in: the vessel's cylinder below the rim (the fill keeps clear
  /// of the baffles and the wall).
  pebble::insert::cylinder_region fill_region() const {
    return {.base = {0, 0, 0}, .axis = {0, 0, 1}, .radius = radius, .length = height};
  }
};

}  // namespace study
