#pragma once
// What a finite wall kind's nearest-point query returns (docs/walls.md, "The contact rule").
#include <pebble/core/vec3.hpp>

namespace pebble::wall {

/// The nearest point of a wall's surface: the distance to it (signed where the kind has a side)
/// and the unit normal there, pointing towards the point asked about.
struct surface_point {
  double distance;  ///< [m]
  vec3 normal;
};

}  // namespace pebble::wall
