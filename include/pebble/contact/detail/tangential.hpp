#pragma once
// The tangential spring update shared by every contact law with sliding friction: frame
// rotation, increment and the Coulomb cap that keeps the spring consistent with the capped
// force (docs/physics/contact.md, "Tangential force"). Written over the number type T
// (core/lanes.hpp); the lane-wise choices reduce to the scalar branches for T = double.
#include <pebble/contact/geometry.hpp>

namespace pebble::contact::detail {

/// Brings xi into the tangent plane of n, keeping its length: the contact frame turns with the
/// bodies, and a spring left out of the plane would push along the normal.
template <class T>
void rotate_into_tangent_plane(vec3_of<T>& xi, const vec3_of<T>& n) noexcept {
  const T before = xi.squaredNorm();
  const auto some = before > 0.0;  // an empty spring stays empty
  if (!lane::any(some)) return;
  const T along = xi.dot(n);
  xi -= along * n;
  // The length is restored by sqrt(before / after) = (1 - s)^(-1/2), s = along^2 / before the
  // share of xi that left the plane. The plane turns little per step: below s = 1e-4 the series
  // to s^4 equals the root to round-off, without the square root.
  const T s = along * along / lane::choose(some, before, T(1.0));
  const auto series = s < 1e-4;
  const T by_series = 1.0 + s * (1.0 / 2 + s * (3.0 / 8 + s * (5.0 / 16 + s * (35.0 / 128))));
  if (lane::all(series)) {
    xi *= by_series;
  } else {
    const T after = xi.squaredNorm();
    const auto rescaled = after > 0.0;
    const T by_root = lane::sqrt(before / lane::choose(rescaled, after, T(1.0)));
    xi *= lane::choose(series, by_series, lane::choose(rescaled, by_root, T(1.0)));
  }
}

/// Advances the spring by the sliding since the last evaluation and returns F_t = -stiffness xi +
/// damping, capped at friction_limit = mu_s F_n. When capped, xi is reset so that the spring alone
/// carries the capped force, xi = -F_t / stiffness: the spring then holds the elastic displacement
/// of a fully mobilised contact, in the direction that resists sliding.
///
/// Resetting to the capped force minus its damping part (LAMMPS' granular pair styles, and the
/// founding physics notes) stores a spring that points the wrong way whenever the damping
/// alone exceeds the friction limit, as it does at first touch in any fast oblique impact; when
/// the stiffness then grows with the overlap, that spring pushes the body along its sliding
/// direction. docs/physics/contact.md gives the measured consequence.
template <class T>
vec3_of<T> spring_force(basic_tangential_spring<T>& spring, const basic_geometry<T>& g,
                        const T& stiffness, const vec3_of<T>& damping,
                        const T& friction_limit) noexcept {
  vec3_of<T>& xi = spring.displacement;
  rotate_into_tangent_plane<T>(xi, g.normal);
  xi += g.tangential_increment;
  vec3_of<T> f = damping - stiffness * xi;
  const T f2 = f.squaredNorm();
  const auto sliding = f2 > friction_limit * friction_limit;
  if (lane::any(sliding)) {
    vec3_of<T> capped = f * (friction_limit / lane::sqrt(lane::choose(sliding, f2, T(1.0))));
    f = lane::choose(sliding, capped, f);
    xi = lane::choose(sliding, vec3_of<T>(capped * (-1.0 / stiffness)), xi);
  }
  return f;
}

}  // namespace pebble::contact::detail
