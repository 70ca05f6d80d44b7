#pragma once
// A flat convex polygon plate (a baffle or a gate of any outline): the vertices, in order round
// the outline, span a plane; touched from both faces and at its rim, moved as a whole by
// simulation::set_wall_motion. The contact is with the nearest point of the plate: over a face its
// projection, beside it the nearest point of an edge or a vertex (a sphere-edge or
// sphere-vertex contact, normal from that point to the element's centre).
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/wall/direction.hpp>
#include <pebble/wall/motion.hpp>
#include <pebble/wall/surface_mesh.hpp>
#include <pebble/wall/surface_point.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string_view>
#include <utility>
#include <vector>

namespace pebble::wall {

struct polygon {
  std::vector<vec3> vertices;  ///< in order round the outline, at least 3 [m]
  /// Velocity of the surface along itself [m/s], tangent to the plate: a conveyor belt, which
  /// drags what it touches while the plate stays where it is.
  vec3 conveyor = vec3::Zero();

  static constexpr std::string_view name = "polygon";
  /// Touched from both faces: its distance is never negative.
  static constexpr bool two_sided = true;

  explicit polygon(std::vector<vec3> outline, const vec3& conveyor_velocity = vec3::Zero())
      : vertices(std::move(outline)), conveyor(conveyor_velocity) {}

  /// Validates: at least three finite vertices, no edge shorter than 1e-9 of the outline's
  /// size, all in one plane (within 1e-9 of the size) and turning one way (convex). Called by
  /// simulation::add_wall.
  void prepare(std::string_view where) {
    using pebble::detail::concat;
    if (vertices.size() < 3)
      throw invalid_parameter(
          concat(where, ".vertices has ", vertices.size(), " points; allowed range [3, inf)"));
    for (std::size_t k = 0; k < vertices.size(); ++k)
      pebble::detail::require_finite_vector(concat(where, ".vertices[", k, "]"), vertices[k]);
    double size = 0;
    for (const vec3& p : vertices) size = std::max(size, (p - vertices[0]).norm());
    vec3 area = vec3::Zero();  // twice the vector area: its direction is the plane's normal
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      const vec3& a = vertices[k];
      const vec3& b = vertices[(k + 1) % vertices.size()];
      const double edge = (b - a).norm();
      if (!(edge > 1e-9 * size))
        throw invalid_parameter(concat(where, ".vertices[", k, "] to the next: edge length ", edge,
                                       "; allowed range (", 1e-9 * size, ", inf)"));
      area += a.cross(b);
    }
    normal_ = detail::unit_direction(concat(where, ": the outline's area vector"), area);
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      const double off_plane = (vertices[k] - vertices[0]).dot(normal_);
      if (std::abs(off_plane) > 1e-9 * size)
        throw invalid_parameter(concat(where, ".vertices[", k, "] lies ", off_plane,
                                       " m off the plane of the others; allowed range [-",
                                       1e-9 * size, ", ", 1e-9 * size, "]"));
      const vec3& a = vertices[k];
      const vec3& b = vertices[(k + 1) % vertices.size()];
      const vec3& c = vertices[(k + 2) % vertices.size()];
      const double turn = (b - a).cross(c - b).dot(normal_) / (size * size);
      if (turn < -1e-12)
        throw invalid_parameter(concat(
            where, ": the outline turns the other way at vertices[", (k + 1) % vertices.size(),
            "] (a polygon wall must be convex); turn ", turn, ", allowed range [0, inf)"));
    }
    detail::require_tangent(concat(where, ".conveyor"), conveyor, normal_);
  }

  /// Distance of x from the nearest point of the plate [m], never negative.
  double signed_distance(const vec3& x) const noexcept { return nearest(x).distance; }
  /// Unit normal at the nearest point, pointing towards x.
  vec3 normal_at(const vec3& x) const noexcept { return nearest(x).normal; }
  vec3 velocity_at(const vec3&) const noexcept { return conveyor; }
  vec3 angular_velocity() const noexcept { return vec3::Zero(); }
  /// Applies a step of whole-wall motion (wall/motion.hpp).
  void move(const rigid_step& step) noexcept {
    for (vec3& p : vertices) p = step.point(p);
    normal_ = step.direction(normal_);
    conveyor = step.direction(conveyor);
  }
  /// The plate's unit normal (the outline runs counter-clockwise about it); set by prepare.
  const vec3& normal() const noexcept { return normal_; }

  /// Writes or reads the outline as it has moved (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(vertices, conveyor, normal_);
  }

  /// The plate, for output.
  void tessellate(surface_mesh& mesh, const display_bounds&) const { mesh.add_convex(vertices); }

  surface_point nearest(const vec3& x) const noexcept {
    const double height = (x - vertices[0]).dot(normal_);
    const vec3 face_normal = height < 0 ? vec3(-normal_) : normal_;
    const vec3 projected = x - height * normal_;
    bool inside = true;
    for (std::size_t k = 0; k < vertices.size() && inside; ++k) {
      const vec3& a = vertices[k];
      const vec3& b = vertices[(k + 1) % vertices.size()];
      inside = (b - a).cross(projected - a).dot(normal_) >= 0;
    }
    if (inside) return {std::abs(height), face_normal};
    vec3 closest = vertices[0];
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      const vec3& a = vertices[k];
      const vec3 edge = vertices[(k + 1) % vertices.size()] - a;
      const double s = std::clamp((x - a).dot(edge) / edge.squaredNorm(), 0.0, 1.0);
      const vec3 candidate = a + s * edge;
      const double d2 = (x - candidate).squaredNorm();
      if (d2 < best) {
        best = d2;
        closest = candidate;
      }
    }
    const double d = std::sqrt(best);
    return {d, d > 0 ? vec3((x - closest) / d) : face_normal};
  }

 private:
  vec3 normal_ = vec3::UnitZ();
};

}  // namespace pebble::wall
