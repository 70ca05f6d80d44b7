#pragma once
// An infinite plane wall, static or translating at a prescribed constant velocity. Elements touch
// it from the side its normal points to.
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/wall/direction.hpp>
#include <pebble/wall/surface_mesh.hpp>

#include <string_view>

namespace pebble::wall {

struct plane {
  vec3 point = vec3::Zero();     ///< any point of the plane [m]
  vec3 normal = vec3::UnitZ();   ///< points into the domain; normalised when the wall is added
  vec3 velocity = vec3::Zero();  ///< translation velocity [m/s]

  static constexpr std::string_view name = "plane";

  /// Validates and normalises; called by simulation::add_wall.
  void prepare(std::string_view where) {
    pebble::detail::require_finite_vector(pebble::detail::concat(where, ".point"), point);
    pebble::detail::require_finite_vector(pebble::detail::concat(where, ".velocity"), velocity);
    normal = detail::unit_direction(pebble::detail::concat(where, ".normal"), normal);
  }

  /// Distance of x from the plane, positive on the domain side [m].
  double signed_distance(const vec3& x) const noexcept { return (x - point).dot(normal); }
  vec3 normal_at(const vec3&) const noexcept { return normal; }
  vec3 velocity_at(const vec3&) const noexcept { return velocity; }
  vec3 angular_velocity() const noexcept { return vec3::Zero(); }
  /// Moves the wall by its prescribed motion over a time h.
  void advance(double h) noexcept { point += h * velocity; }
  /// Largest displacement of any wall point over a time h, for the neighbour-list skin.
  double displacement(double h) const noexcept { return h * velocity.norm(); }
  /// The part of the plane across the elements' box (grown by half its size each way), for
  /// output: a square centred where the box's centre projects onto the plane.
  void tessellate(surface_mesh& mesh, const display_bounds& bounds) const {
    const vec3 middle = 0.5 * (bounds.low + bounds.high);
    const double half = (bounds.high - bounds.low).norm() + 1e-3;  // a point-sized box shows too
    const vec3 centre = middle - (middle - point).dot(normal) * normal;
    const vec3 u = half * detail::any_perpendicular(normal), v = normal.cross(u);
    mesh.add_convex({centre - u - v, centre + u - v, centre + u + v, centre - u + v});
  }
};

}  // namespace pebble::wall
