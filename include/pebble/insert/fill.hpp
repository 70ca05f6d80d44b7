#pragma once
// Random non-overlapping insertion (pebble's counterpart of LIGGGHTS's insert/pack or YADE's
// makeCloud): sizes drawn from a size_distribution, centres drawn uniformly in a region
// (insert/regions.hpp) until the particle lies inside it, clear of every particle already
// there or placed before and of every enabled wall; to a count, a mass or a packing fraction of
// the region. Spheres take the drawn diameter; clumps are a template scaled so that its
// equivalent-volume (or bounding) diameter is the drawn one, turned at random (uniform over
// rotations, or over axis directions) or all alike, every element checked. A particle that finds
// no free place in `attempts` tries ends the fill: the report says how many were placed and that
// the target was not met (a region can be full); the fill never loops for ever.
#include <pebble/core/error.hpp>
#include <pebble/core/materials.hpp>
#include <pebble/core/particle_id.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/detail/sphere_hash.hpp>
#include <pebble/insert/orientations.hpp>
#include <pebble/insert/random_stream.hpp>
#include <pebble/insert/size_distribution.hpp>
#include <pebble/shape/axisymmetric_clump.hpp>
#include <pebble/shape/clump.hpp>
#include <pebble/shape/sphere.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

namespace pebble::insert {

/// What to fill to: a number of particles, their mass [kg] or their volume as a fraction of the
/// region's.
struct fill_target {
  enum class kind { count, mass, packing_fraction } what = kind::count;
  double amount = 0;

  static fill_target count(std::size_t n) { return {kind::count, static_cast<double>(n)}; }
  static fill_target mass(double kilograms) { return {kind::mass, kilograms}; }
  static fill_target packing_fraction(double phi) { return {kind::packing_fraction, phi}; }
};

/// How a fill went.
struct fill_report {
  std::vector<particle_id> particles;  ///< the particles placed, in order
  std::size_t placed = 0;
  double mass = 0;        ///< [kg]
  double volume = 0;      ///< of the placed spheres [m^3]
  bool complete = false;  ///< the target was met

  /// Writes or reads the report (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(particles, placed, mass, volume, complete);
  }
};

/// Which diameter of a clump a size distribution gives.
enum class clump_diameter {
  equivalent_volume,  ///< of the sphere of equal volume (sieve and laser PSDs are read so)
  bounding            ///< of the smallest sphere about the centroid that holds the clump
};

/// How a clump's turn is given to simulation::add: an axis, or a rotation.
template <class Shape>
struct orientation_for;
template <>
struct orientation_for<shape::axisymmetric_clump> {
  using type = vec3;
};
template <>
struct orientation_for<shape::clump> {
  using type = Eigen::Quaterniond;
};

/// Clumps to insert: copies of `shape` scaled (shape.scaled, exact mass properties) so that
/// their `diameter` follows `sizes`, turned at random or all to `orientation`.
template <class Shape>
struct clump_sizes {
  Shape shape;
  size_distribution sizes;
  clump_diameter diameter = clump_diameter::equivalent_volume;
  std::optional<typename orientation_for<Shape>::type> orientation = {};  ///< none: random

  /// The template's own diameter of the chosen kind [m].
  double template_diameter() const {
    return diameter == clump_diameter::bounding ? 2 * shape.bounding_radius()
                                                : std::cbrt(6 * shape.volume() / std::numbers::pi);
  }
  /// The template scaled to diameter d (the template itself at its own diameter).
  Shape sized(double d) const {
    const double factor = d / template_diameter();
    return factor == 1 ? shape : shape.scaled(factor);
  }
  /// The given orientation, or a random one.
  typename orientation_for<Shape>::type turn(random_stream& random) const {
    return orientation ? *orientation
                       : random_orientation<typename orientation_for<Shape>::type>(random);
  }
  /// The largest element radius any drawn clump has [m].
  double largest_element() const {
    double r = 0;
    for (const auto& e : shape.elements()) r = std::max(r, e.radius);
    return r * sizes.largest() / template_diameter();
  }
};

namespace fill_detail {

/// Where a new particle may go: inside the region, clear of every element already in the
/// simulation or placed since, and of every enabled wall. Owns the hash of the elements.
template <class Simulation, class Region>
class free_space {
 public:
  free_space(const Simulation& sim, const Region& region, double largest_element)
      : sim_(sim), region_(region), placed_(2 * largest_of(sim, largest_element)) {
    const auto& x = sim.bodies().element_positions();
    const auto& r = sim.bodies().element_radii();
    for (std::size_t e = 0; e < x.size(); ++e) placed_.add(x[e], r[e]);
  }
  /// Whether every element sphere (centre, radius) fits.
  bool free(const std::vector<std::pair<vec3, double>>& elements) const {
    return std::all_of(elements.begin(), elements.end(),
                       [&](const auto& e) { return free(e.first, e.second); });
  }
  /// The elements are taken: later particles must keep clear of them.
  void take(const std::vector<std::pair<vec3, double>>& elements) {
    for (const auto& [x, r] : elements) placed_.add(x, r);
  }

 private:
  static double largest_of(const Simulation& sim, double largest) {
    for (const double r : sim.bodies().element_radii()) largest = std::max(largest, r);
    return largest;
  }
  bool free(const vec3& centre, double radius) const {
    if (!region_.holds(centre, radius) || placed_.overlaps(centre, radius)) return false;
    bool clear = true;
    sim_.for_each_wall([&](const auto& w, auto, const vec3&) {
      clear = clear && w.signed_distance(centre) >= radius;
    });
    return clear;
  }

  const Simulation& sim_;
  const Region& region_;
  pebble::detail::sphere_hash placed_;
};

/// The element spheres of `shape` placed at `centre` turned by `turn` (ignored for spheres).
template <class Simulation, class Shape, class Turn>
std::vector<std::pair<vec3, double>> element_spheres_of(const Shape& shape, const vec3& centre,
                                                        const Turn& turn) {
  if constexpr (Simulation::has_orientation)
    return Simulation::bodies_type::element_spheres(shape, centre, turn);
  else
    return {{centre, shape.radius}};
}

/// Adds the body to the simulation; returns its handle.
template <class Simulation, class Shape, class Turn>
particle_id add_body(Simulation& sim, const Shape& shape, material_id mat, const vec3& centre,
                     const Turn& turn) {
  if constexpr (Simulation::has_orientation)
    return sim.add(shape, mat, centre, turn);
  else
    return sim.add(shape, mat, centre);
}

/// The fill itself, for any shape: `draw_shape(random)` gives the next particle's shape and
/// `turned(random)` its orientation (ignored for spheres).
template <class Simulation, class Region, class DrawShape, class Turn>
fill_report fill_bodies(Simulation& sim, Region& region, material_id mat, fill_target target,
                        random_stream& random, std::size_t attempts, double largest_element,
                        DrawShape&& draw_shape, Turn&& turned) {
  const char* where = "insert::fill";
  region.prepare(pebble::detail::concat(where, ": region"));
  pebble::detail::require_positive(pebble::detail::concat(where, ": target amount"), target.amount);
  if (target.what == fill_target::kind::packing_fraction)
    pebble::detail::require_in_range(pebble::detail::concat(where, ": packing fraction"),
                                     target.amount, 0, pebble::detail::bound::open, 1,
                                     pebble::detail::bound::open);
  if (attempts == 0)
    throw invalid_parameter(
        pebble::detail::concat(where, ": attempts = 0; allowed range [1, inf)"));
  const double density = sim.material_registry()[mat].density;
  free_space<Simulation, Region> space(sim, region, largest_element);

  const auto met = [&](const fill_report& so_far) {
    switch (target.what) {
      case fill_target::kind::count:
        return static_cast<double>(so_far.placed) >= target.amount;
      case fill_target::kind::mass:
        return so_far.mass >= target.amount;
      case fill_target::kind::packing_fraction:
        return so_far.volume >= target.amount * region.volume();
    }
    return true;
  };
  fill_report report;
  while (!met(report)) {
    const auto shape = draw_shape(random);
    bool found = false;
    vec3 centre;
    decltype(turned(random)) turn{};
    std::vector<std::pair<vec3, double>> elements;
    for (std::size_t a = 0; a < attempts && !found; ++a) {
      centre = region.draw(random);
      turn = turned(random);
      elements = element_spheres_of<Simulation>(shape, centre, turn);
      found = space.free(elements);
    }
    if (!found) return report;  // full: the report says how far it got
    report.particles.push_back(add_body(sim, shape, mat, centre, turn));
    space.take(elements);
    ++report.placed;
    report.volume += shape.volume();
    report.mass += density * shape.volume();
  }
  report.complete = true;
  return report;
}

}  // namespace fill_detail

/// Fills `region` of `sim` with spheres of material `mat` whose diameters follow `sizes`; see
/// the header comment.
template <class Simulation, class Region>
fill_report fill(Simulation& sim, Region region, const size_distribution& sizes, material_id mat,
                 fill_target target, random_stream& random, std::size_t attempts = 1000) {
  return fill_detail::fill_bodies(
      sim, region, mat, target, random, attempts, sizes.largest() / 2,
      [&](random_stream& g) { return shape::sphere{sizes.draw(g) / 2}; },
      [](random_stream&) { return 0; });
}

/// Fills `region` of `sim` with clumps of material `mat` scaled and turned as `clumps` says; see
/// the header comment.
template <class Simulation, class Region, class Shape>
fill_report fill(Simulation& sim, Region region, const clump_sizes<Shape>& clumps, material_id mat,
                 fill_target target, random_stream& random, std::size_t attempts = 1000) {
  static_assert(std::is_same_v<typename Simulation::shape_type, Shape>,
                "the clumps must be of the simulation's shape");
  return fill_detail::fill_bodies(
      sim, region, mat, target, random, attempts, clumps.largest_element(),
      [&](random_stream& g) { return clumps.sized(clumps.sizes.draw(g)); },
      [&](random_stream& g) { return clumps.turn(g); });
}

}  // namespace pebble::insert
