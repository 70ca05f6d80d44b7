#pragma once
// A lattice fill for dense starts: particles placed on the sites of a simple cubic or a
// face-centred cubic lattice that lie in the region, skipping the sites where a particle would
// leave the region, overlap one already there or cross a wall. The nearest-neighbour distance
// of the sites is the largest diameter the sizes can draw times (1 + gap), so no two placed
// particles touch whatever is drawn (clumps: the largest bounding diameter, so any orientation
// fits). Face-centred cubic sites at equal spheres and no gap give phi = pi / (3 sqrt 2) =
// 0.7405 away from the boundaries, simple cubic pi / 6 = 0.5236; a bed poured from a lattice
// start settles from a known, dense state instead of the 0.38 at which random insertion jams.
#include <pebble/core/error.hpp>
#include <pebble/insert/fill.hpp>
#include <pebble/insert/regions.hpp>

#include <cmath>
#include <cstdint>
#include <optional>

namespace pebble::insert {

enum class lattice_kind {
  simple_cubic,       ///< sites on a cube of edge a = spacing
  face_centred_cubic  ///< cubes of edge sqrt(2) spacing with their face centres: nearest sites one
                      ///< spacing apart
};

struct lattice_options {
  lattice_kind kind = lattice_kind::face_centred_cubic;
  double gap = 0.01;      ///< between the largest particles, as a fraction of their diameter
  std::size_t limit = 0;  ///< at most this many particles (0: as many as fit)
};

namespace fill_detail {

/// The lattice loop for any shape: `draw_shape`, `turned` and the nearest-site distance.
template <class Simulation, class Region, class DrawShape, class Turn>
fill_report fill_lattice(Simulation& sim, Region& region, material_id mat, lattice_options options,
                         random_stream& random, double largest_element, double site_distance,
                         DrawShape&& draw_shape, Turn&& turned) {
  const char* where = "insert::lattice_fill";
  region.prepare(pebble::detail::concat(where, ": region"));
  pebble::detail::require_non_negative(pebble::detail::concat(where, ": gap"), options.gap);
  free_space<Simulation, Region> space(sim, region, largest_element);
  const double spacing = site_distance * (1 + options.gap);
  const bool fcc = options.kind == lattice_kind::face_centred_cubic;
  const double edge = fcc ? std::sqrt(2.0) * spacing : spacing;
  static constexpr double fcc_basis[4][3] = {
      {0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  const int basis = fcc ? 4 : 1;
  const box_region bounds = region.bounding_box();
  const vec3 origin = bounds.low + vec3::Constant(0.5 * site_distance);
  const auto cells = ((bounds.high - origin) / edge).array().floor().template cast<long>() + 1;
  const double density = sim.material_registry()[mat].density;
  fill_report report;
  for (long k = 0; k < cells.z(); ++k)
    for (long j = 0; j < cells.y(); ++j)
      for (long i = 0; i < cells.x(); ++i)
        for (int b = 0; b < basis; ++b) {
          if (options.limit > 0 && report.placed >= options.limit) {
            report.complete = true;
            return report;
          }
          const vec3 site = origin + edge * vec3(static_cast<double>(i) + fcc_basis[b][0],
                                                 static_cast<double>(j) + fcc_basis[b][1],
                                                 static_cast<double>(k) + fcc_basis[b][2]);
          const auto shape = draw_shape(random);
          const auto turn = turned(random);
          const auto elements = element_spheres_of<Simulation>(shape, site, turn);
          if (!space.free(elements)) continue;
          report.particles.push_back(add_body(sim, shape, mat, site, turn));
          space.take(elements);
          ++report.placed;
          report.volume += shape.volume();
          report.mass += density * shape.volume();
        }
  report.complete = options.limit == 0;
  return report;
}

}  // namespace fill_detail

/// Spheres with diameters from `sizes` on the lattice sites in `region`; see the header comment.
/// complete is false when a limit was set and not reached.
template <class Simulation, class Region>
fill_report lattice_fill(Simulation& sim, Region region, const size_distribution& sizes,
                         material_id mat, random_stream& random, lattice_options options = {}) {
  return fill_detail::fill_lattice(
      sim, region, mat, options, random, sizes.largest() / 2, sizes.largest(),
      [&](random_stream& g) { return shape::sphere{sizes.draw(g) / 2}; },
      [](random_stream&) { return 0; });
}

/// Clumps scaled and turned as `clumps` says on the lattice sites in `region`.
template <class Simulation, class Region, class Shape>
fill_report lattice_fill(Simulation& sim, Region region, const clump_sizes<Shape>& clumps,
                         material_id mat, random_stream& random, lattice_options options = {}) {
  const double largest_bounding =
      2 * clumps.shape.bounding_radius() * clumps.sizes.largest() / clumps.template_diameter();
  return fill_detail::fill_lattice(
      sim, region, mat, options, random, clumps.largest_element(), largest_bounding,
      [&](random_stream& g) { return clumps.sized(clumps.sizes.draw(g)); },
      [&](random_stream& g) { return clumps.turn(g); });
}

}  // namespace pebble::insert
