#pragma once
// The grains of the oedometer study: Klaipeda sand as spheres, or as the twelve multi-sphere
// shapes of the paper (6 to 8 spheres each, aspect ratios 1.11 to 1.92), with the sizes of its
// Table 2 and the material of its Table 1 (E scaled down by 16900). The paper shows its grain
// size distribution and its twelve shapes as figures only: the sizes here are uniform by number
// between Table 2's bounds (the maximal diameter, for a clump its bounding diameter), the
// twelve aspect ratios evenly spaced over the paper's range and the element counts 6, 7, 8 in
// turn (shape::generate::sand_grain).
#include <pebble/clumps.hpp>
#include <pebble/insert/fill.hpp>
#include <pebble/shape/generate/sand.hpp>

#include <string>
#include <vector>

namespace study {

struct sand_material {
  double density = 2650;        ///< [kg/m^3]
  double young = 78e9 / 16900;  ///< E' [Pa], 4.62 MPa
  double poisson = 0.17;
  double friction = 0.3;     ///< grain-grain and grain-wall
  double restitution = 0.5;  ///< normal, grain-grain and grain-wall
};

struct grain_sizes {
  double smallest, largest;  ///< maximal diameter [m]
};

inline grain_sizes sphere_sizes() {
  return {0.19e-3, 0.50e-3};
}
inline grain_sizes clump_sizes() {
  return {0.15e-3, 0.50e-3};
}

/// The twelve multi-sphere grains, of unit volume (fill scales them to their drawn size).
inline std::vector<pebble::shape::clump> twelve_grains() {
  std::vector<pebble::shape::clump> grains;
  for (int k = 0; k < 12; ++k) {
    const double aspect = 1.11 + (1.92 - 1.11) * k / 11.0;
    grains.push_back(pebble::shape::generate::sand_grain(
        "grain-" + std::to_string(k + 1), 6 + k % 3, aspect, 1e-9, static_cast<unsigned>(100 + k)));
  }
  return grains;
}

/// Fills `region` of `sim` with spheres to `solid_volume` [m^3].
template <class Simulation, class Region>
pebble::insert::fill_report fill_grains(
    Simulation& sim, const Region& region, pebble::material_id sand, double density,
    double solid_volume,
    pebble::insert::random_stream& random) requires(!Simulation::has_orientation) {
  const auto sizes = sphere_sizes();
  return pebble::insert::fill(
      sim, region, pebble::insert::size_distribution::uniform(sizes.smallest, sizes.largest), sand,
      pebble::insert::fill_target::mass(density * solid_volume), random);
}

/// Fills `region` of `sim` with the twelve grains, a twelfth of `solid_volume` each, turned at
/// random.
template <class Simulation, class Region>
pebble::insert::fill_report fill_grains(
    Simulation& sim, const Region& region, pebble::material_id sand, double density,
    double solid_volume,
    pebble::insert::random_stream& random) requires(Simulation::has_orientation) {
  const auto sizes = clump_sizes();
  pebble::insert::fill_report all;
  all.complete = true;
  for (const auto& grain : twelve_grains()) {
    const pebble::insert::clump_sizes<pebble::shape::clump> drawn{
        grain, pebble::insert::size_distribution::uniform(sizes.smallest, sizes.largest),
        pebble::insert::clump_diameter::bounding};
    const auto one = pebble::insert::fill(
        sim, region, drawn, sand, pebble::insert::fill_target::mass(density * solid_volume / 12),
        random);
    all.placed += one.placed;
    all.mass += one.mass;
    all.volume += one.volume;
    all.complete = all.complete && one.complete;
  }
  return all;
}

}  // namespace study
