#pragma once
// What a wall kind must provide: distance, normal and velocity at a point, and its prescribed
// motion. check_wall<T>() names each missing member.
#include <pebble/core/vec3.hpp>
#include <pebble/wall/surface_mesh.hpp>

#include <concepts>
#include <string_view>

namespace pebble::wall {

template <class T>
concept HasGeometry = requires(const T w, const vec3& x) {
  { w.signed_distance(x) }
  noexcept->std::convertible_to<double>;
  { w.normal_at(x) }
  noexcept->std::convertible_to<vec3>;
};

template <class T>
concept HasMotion = requires(T w, const T cw, const vec3& x, double h) {
  { cw.velocity_at(x) }
  noexcept->std::convertible_to<vec3>;
  { cw.angular_velocity() }
  noexcept->std::convertible_to<vec3>;
  { w.advance(h) }
  noexcept;
  { cw.displacement(h) }
  noexcept->std::convertible_to<double>;
};

template <class T>
concept Drawable = requires(const T w, surface_mesh& mesh, const display_bounds& bounds) {
  w.tessellate(mesh, bounds);
};

template <class T>
concept Wall = std::copyable<T> && HasGeometry<T> && HasMotion<T> && Drawable<T> &&
    requires(T w, std::string_view where) {
  { T::name } -> std::convertible_to<std::string_view>;
  w.prepare(where);
};

template <class T>
constexpr bool check_wall() {
  static_assert(std::copyable<T>, "a wall kind must be a copyable value type");
  static_assert(HasGeometry<T>,
                "a wall kind needs signed_distance(x) and normal_at(x), const noexcept");
  static_assert(HasMotion<T>,
                "a wall kind needs velocity_at(x), angular_velocity(), advance(h) and "
                "displacement(h), noexcept");
  static_assert(Drawable<T>,
                "a wall kind needs tessellate(surface_mesh&, const display_bounds&) const, the "
                "triangles that show it in the output");
  static_assert(
      requires {
        { T::name } -> std::convertible_to<std::string_view>;
      },
      "a wall kind needs static constexpr std::string_view name");
  static_assert(
      requires(T w, std::string_view where) { w.prepare(where); },
      "a wall kind needs prepare(where), validating and normalising its parameters");
  return true;
}

}  // namespace pebble::wall
