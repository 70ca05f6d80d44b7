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

/// Wall w's nearest surface point to x in one query: a kind with nearest(x) answers both the
/// distance and the normal at once (finite kinds compute them together); any other kind is asked
/// for its signed distance and its normal.
template <class Wall>
surface_point surface_at(const Wall& w, const vec3& x) noexcept {
  if constexpr (requires { w.nearest(x); })
    return w.nearest(x);
  else
    return {w.signed_distance(x), w.normal_at(x)};
}

}  // namespace pebble::wall
