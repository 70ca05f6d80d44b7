#pragma once
// Angular speeds of walls that turn about their own axis (their `spin`).
namespace pebble::wall {

/// Revolutions per minute as an angular speed [rad/s]: `spin = wall::rpm(300)`.
constexpr double rpm(double revolutions_per_minute) noexcept {
  return revolutions_per_minute * 2 * 3.14159265358979323846 / 60;
}

}  // namespace pebble::wall
