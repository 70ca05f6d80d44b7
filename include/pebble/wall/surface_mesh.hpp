#pragma once
// Triangles that show a wall's surface in the output (io/vtk_writer.hpp). Each wall kind adds
// its own with `tessellate(mesh, bounds)`; the bounds are the box of the elements, which a wall
// without edges (a plane) is drawn across. Curved surfaces take `segments` facets round.
#include <pebble/core/vec3.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pebble::wall {

/// An axis-aligned box [m].
struct display_bounds {
  vec3 low = vec3::Zero(), high = vec3::Zero();
};

struct surface_mesh {
  static constexpr int segments = 64;  ///< facets round a circle

  std::vector<vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  std::uint32_t add_point(const vec3& p) {
    points.push_back(p);
    return static_cast<std::uint32_t>(points.size() - 1);
  }
  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    triangles.push_back({a, b, c});
  }
  /// A convex outline, as a fan from its first point.
  void add_convex(const std::vector<vec3>& outline) {
    const std::uint32_t first = add_point(outline[0]);
    for (std::size_t k = 1; k < outline.size(); ++k) add_point(outline[k]);
    for (std::uint32_t k = 1; k + 1 < outline.size(); ++k)
      add_triangle(first, first + k, first + k + 1);
  }
  /// The band between two circles about the unit `axis`: centre_a with radius_a and centre_b
  /// with radius_b (a cylinder's side, a frustum's, an annulus when the centres coincide).
  void add_band(const vec3& axis, const vec3& across, const vec3& centre_a, double radius_a,
                const vec3& centre_b, double radius_b) {
    const vec3 third = axis.cross(across);
    const auto start = static_cast<std::uint32_t>(points.size());
    for (int k = 0; k < segments; ++k) {
      const double angle = 2 * 3.14159265358979323846 * k / segments;
      const vec3 radial = std::cos(angle) * across + std::sin(angle) * third;
      add_point(centre_a + radius_a * radial);
      add_point(centre_b + radius_b * radial);
    }
    for (std::uint32_t k = 0; k < segments; ++k) {
      const std::uint32_t a = start + 2 * k, b = a + 1;
      const std::uint32_t next_a = start + 2 * ((k + 1) % segments), next_b = next_a + 1;
      add_triangle(a, next_a, b);
      add_triangle(b, next_a, next_b);
    }
  }
};

}  // namespace pebble::wall
