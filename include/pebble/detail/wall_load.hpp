#pragma once
// What the elements exert on one wall in a load evaluation.
#include <pebble/core/vec3.hpp>

namespace pebble::detail {

/// The load the elements exert on a wall: the force, and its torque about the origin of
/// coordinates (the torque about any point p is torque - p x force).
struct wall_load {
  vec3 force = vec3::Zero(), torque = vec3::Zero();

  wall_load& operator+=(const wall_load& other) noexcept {
    force += other.force;
    torque += other.torque;
    return *this;
  }
};

}  // namespace pebble::detail
