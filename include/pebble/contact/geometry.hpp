#pragma once
// What every contact law receives and returns. The normal points from element i towards element
// j (or into the wall), the overlap is positive while touching, the normal speed is positive
// while the surfaces approach (docs/physics/contact.md, "Geometry"). Each type is written over
// its number type T (core/lanes.hpp): double for one contact, a batch for one contact per lane;
// the plain names are the scalar ones.
#include <pebble/core/lanes.hpp>

namespace pebble::contact {

template <class T>
struct basic_geometry {
  vec3_of<T> normal;               ///< unit vector from i towards j
  T overlap;                       ///< delta > 0 [m]
  T normal_speed;                  ///< v_n = v_rel . n, positive while closing [m/s]
  vec3_of<T> tangential_velocity;  ///< v_t = v_rel - v_n n, velocity of i relative to j [m/s]
  /// How far i's surface slid over j's in the tangent plane since the last evaluation: the
  /// tangential part of the relative velocity that moved the positions, times the step the
  /// histories advance by (zero when loads are re-evaluated without a step) [m].
  vec3_of<T> tangential_increment;
  T effective_radius;  ///< R* [m]
  T effective_mass;    ///< m* [kg]
};
using geometry = basic_geometry<double>;

template <class T>
struct basic_force {
  T normal = T(0.0);          ///< repulsive magnitude F_n >= 0, after the no-attraction clamp [N]
  T normal_elastic = T(0.0);  ///< elastic part of F_n before damping and clamp [N]
  vec3_of<T> tangential = vec3_of<T>::Zero();  ///< tangential force on i [N]
};
using force = basic_force<double>;

/// The tangential spring: the accumulated tangential displacement of i relative to j, kept in
/// the current tangent plane. A default-constructed value means "no contact".
template <class T>
struct basic_tangential_spring {
  vec3_of<T> displacement =
      vec3_of<T>::Zero();  ///< xi [m], accumulated from the sliding of i over j

  /// The spring seen from j: the neighbour list may swap a pair's sides when the bodies are
  /// re-sorted, and the relative motion, hence xi, changes sign with them.
  void mirror() noexcept { displacement = -displacement; }
};
using tangential_spring = basic_tangential_spring<double>;

}  // namespace pebble::contact
