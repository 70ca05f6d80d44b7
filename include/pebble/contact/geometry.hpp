#pragma once
// What every contact law receives and returns. The normal points from element i towards element
// j (or into the wall), the overlap is positive while touching, the normal speed is positive
// while the surfaces approach (docs/physics/contact.md, "Geometry").
#include <pebble/core/vec3.hpp>

namespace pebble::contact {

struct geometry {
  vec3 normal;               ///< unit vector from i towards j
  double overlap;            ///< delta > 0 [m]
  double normal_speed;       ///< v_n = v_rel . n, positive while closing [m/s]
  vec3 tangential_velocity;  ///< v_t = v_rel - v_n n, velocity of i relative to j [m/s]
  /// How far i's surface slid over j's in the tangent plane since the last evaluation: the
  /// tangential part of the relative velocity that moved the positions, times the step the
  /// histories advance by (zero when loads are re-evaluated without a step) [m].
  vec3 tangential_increment;
  double effective_radius;  ///< R* [m]
  double effective_mass;    ///< m* [kg]
};

struct force {
  double normal = 0;          ///< repulsive magnitude F_n >= 0, after the no-attraction clamp [N]
  double normal_elastic = 0;  ///< elastic part of F_n before damping and clamp [N]
  vec3 tangential = vec3::Zero();  ///< tangential force on i [N]
};

/// The tangential spring: the accumulated tangential displacement of i relative to j, kept in
/// the current tangent plane. A default-constructed value means "no contact".
struct tangential_spring {
  vec3 displacement = vec3::Zero();  ///< xi [m], accumulated from the sliding of i over j

  /// The spring seen from j: the neighbour list may swap a pair's sides when the bodies are
  /// re-sorted, and the relative motion, hence xi, changes sign with them.
  void mirror() noexcept { displacement = -displacement; }
};

}  // namespace pebble::contact
