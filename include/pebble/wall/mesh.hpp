#pragma once
// A triangle-mesh wall (a vessel, a hopper or a blade from a CAD file; io/stl_reader.hpp reads
// STL): triangles touched from both faces and at their edges and corners, static or moved as a
// whole by simulation::set_wall_motion. The triangles are shared between copies and stay in the
// mesh's own frame; the wall's pose maps them into the world (x = rotation x_mesh + offset), so
// moving a mesh of many thousand triangles costs one matrix product per step.
//
// Contacts follow wall/mesh_contact_rule.hpp (docs/walls.md, "Triangle meshes"): over a flat or
// convex region an element has one contact, whose point and normal move continuously from
// triangle to triangle; in a concave corner it has one per face it presses.
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/wall/mesh_contact_rule.hpp>
#include <pebble/wall/mesh_geometry.hpp>
#include <pebble/wall/motion.hpp>
#include <pebble/wall/surface_mesh.hpp>
#include <pebble/wall/surface_point.hpp>
#include <pebble/wall/triangle.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

namespace pebble::wall {

struct mesh {
  static constexpr std::string_view name = "mesh";
  /// Touched from both faces: its distance is never negative.
  static constexpr bool two_sided = true;

  /// The triangles `triangles` (indices into `vertices`, counter-clockwise about the face's
  /// normal) in the world frame; validated here (mesh_geometry), errors naming `where`.
  mesh(std::vector<vec3> vertices, const std::vector<triangle_indices>& triangles,
       std::string_view where = "wall::mesh")
      : geometry(std::make_shared<const mesh_geometry>(std::move(vertices), triangles, where)) {}
  explicit mesh(std::shared_ptr<const mesh_geometry> shared) : geometry(std::move(shared)) {}

  std::shared_ptr<const mesh_geometry> geometry;
  mat3 rotation = mat3::Identity();  ///< the pose: x = rotation x_mesh + offset
  vec3 offset = vec3::Zero();        ///< [m]

  /// Writes or reads the pose (checkpoints: core/archive.hpp). The triangles are the reader's
  /// own mesh, which must have as many as the writer's.
  template <class Archive>
  void persist(Archive& a) {
    const std::uint64_t own = geometry ? geometry->triangles() : 0;
    std::uint64_t triangles = own;
    a(triangles, rotation, offset);
    if constexpr (Archive::loading)
      if (triangles != own)
        a.fail(pebble::detail::concat("a mesh wall had ", triangles,
                                      " triangles, the simulation's has ", own,
                                      ": add the same mesh before loading"));
  }

  void prepare(std::string_view where) const {
    if (!geometry) throw invalid_parameter(pebble::detail::concat(where, " has no triangles"));
  }

  vec3 to_mesh(const vec3& x) const noexcept { return rotation.transpose() * (x - offset); }
  vec3 to_world(const vec3& x) const noexcept { return rotation * x + offset; }

  /// The nearest point of the whole mesh (every triangle; for scene checks and output, not the
  /// contact loop): distance, never negative, and the unit normal towards x.
  surface_point nearest(const vec3& x) const noexcept {
    const vec3 local = to_mesh(x);
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_t = 0;
    vec3 closest = vec3::Zero();
    for (std::size_t t = 0; t < geometry->triangles(); ++t) {
      const auto& c = geometry->corners(t);
      const vec3 p = nearest_on_triangle(local, c[0], c[1], c[2]).point;
      const double d2 = (local - p).squaredNorm();
      if (d2 < best) {
        best = d2;
        closest = p;
        best_t = t;
      }
    }
    const mesh_touch touch{closest, best, static_cast<std::uint32_t>(best_t), 0,
                           triangle_feature::face};
    return {std::sqrt(best), normal_of(touch, local)};
  }
  /// The unit normal of contact `touch` of an element centred at `local` (mesh frame), from the
  /// wall to the element in the world frame; the face's normal on the element's side for a centre
  /// on the surface.
  vec3 normal_of(const mesh_touch& touch, const vec3& local) const noexcept {
    const vec3 away = local - touch.point;
    const double d = std::sqrt(touch.distance2);
    const vec3& face = geometry->normal(touch.triangle);
    return rotation * (d > 0 ? vec3(away / d) : (away.dot(face) < 0 ? vec3(-face) : face));
  }
  double signed_distance(const vec3& x) const noexcept { return nearest(x).distance; }
  vec3 normal_at(const vec3& x) const noexcept { return nearest(x).normal; }
  vec3 velocity_at(const vec3&) const noexcept { return vec3::Zero(); }
  vec3 angular_velocity() const noexcept { return vec3::Zero(); }
  /// Applies a step of whole-wall motion to the pose (wall/motion.hpp).
  void move(const rigid_step& step) noexcept {
    rotation = step.turn * rotation;
    offset = step.point(offset);
  }

  /// The triangles, for output.
  void tessellate(surface_mesh& out, const display_bounds&) const {
    for (std::size_t t = 0; t < geometry->triangles(); ++t) {
      const auto& c = geometry->corners(t);
      out.add_convex({to_world(c[0]), to_world(c[1]), to_world(c[2])});
    }
  }
};

}  // namespace pebble::wall
