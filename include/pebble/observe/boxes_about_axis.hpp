#pragma once
// A sampling_grid layout (observe/sampling_grid.hpp) of measurement boxes placed about an axis,
// the cells in which a coater's, a mixer's or a drum's flow is measured (the seed-coater
// paper's 50 mm cubes before and after a baffle). Each box is given by its centre's distance
// from the axis, azimuth and height along it, and has its edges along the radial, tangential and
// axial directions at that azimuth. The components are radial, tangential (counterclockwise
// about the axis) and axial at each particle's own position, as a camera tracking particles
// reads them (V_r = V_x cos theta + V_y sin theta, V_theta = -V_x sin theta + V_y cos theta for
// the z axis, theta the particle's angular position from x). A particle in two boxes counts in
// the first.
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/observe/sampling_grid.hpp>
#include <pebble/wall/direction.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace pebble {

struct boxes_about_axis {
  struct box {
    double radius = 0;   ///< of the centre from the axis [m]
    double azimuth = 0;  ///< of the centre, from `reference`, counterclockwise about the axis [rad]
    double height = 0;   ///< of the centre along the axis from `base` [m]
    vec3 size = vec3::Zero();  ///< edges: radial, tangential, axial [m]
  };
  vec3 base = vec3::Zero();
  vec3 axis = vec3::UnitZ();       ///< normalised by prepare
  vec3 reference = vec3::UnitX();  ///< azimuth 0; made perpendicular to the axis by prepare
  std::vector<box> boxes;
  vec3 across = vec3::UnitY();  ///< axis x reference, set by prepare

  static constexpr auto component_names = cylindrical_component_names;
  static constexpr auto coordinate_names = cylindrical_coordinate_names;

  void prepare(const std::string& where) {
    detail::require_finite_vector(detail::concat(where, ": base"), base);
    axis = wall::detail::unit_direction(detail::concat(where, ": axis"), axis);
    reference = wall::detail::unit_direction(detail::concat(where, ": reference"),
                                             reference - reference.dot(axis) * axis);
    across = axis.cross(reference);
    if (boxes.empty())
      throw invalid_parameter(detail::concat(where, ": no boxes; allowed [1, inf)"));
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      const std::string at = detail::concat(where, ": box #", k);
      detail::require_non_negative(at + " radius", boxes[k].radius);
      detail::require_finite(at + " azimuth", boxes[k].azimuth);
      detail::require_finite(at + " height", boxes[k].height);
      for (int i = 0; i < 3; ++i)
        detail::require_positive(detail::concat(at, " size[", i, "]"), boxes[k].size[i]);
    }
  }
  std::size_t size() const noexcept { return boxes.size(); }
  std::optional<std::size_t> cell_of(const vec3& x) const noexcept {
    const vec3 offset = x - base;
    const double u = offset.dot(reference), w = offset.dot(across), z = offset.dot(axis);
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      const box& b = boxes[k];
      const double c = std::cos(b.azimuth), s = std::sin(b.azimuth);
      const double du = u - b.radius * c, dw = w - b.radius * s;
      const double radial = du * c + dw * s, tangential = -du * s + dw * c;
      if (std::abs(radial) < 0.5 * b.size.x() && std::abs(tangential) < 0.5 * b.size.y() &&
          std::abs(z - b.height) < 0.5 * b.size.z())
        return k;
    }
    return std::nullopt;
  }
  double volume(std::size_t cell) const noexcept { return boxes[cell].size.prod(); }
  /// The box's centre as (r, theta, z).
  vec3 centre(std::size_t cell) const noexcept {
    return {boxes[cell].radius, boxes[cell].azimuth, boxes[cell].height};
  }
  vec3 components(const vec3& x, const vec3& v) const noexcept {
    return cylindrical_components(base, axis, x, v);
  }
};

}  // namespace pebble
