#pragma once
// The tangential spring update shared by every contact law with sliding friction: frame
// rotation, increment and the Coulomb cap that keeps the spring consistent with the capped
// force (docs/physics/contact.md, "Tangential force").
#include <pebble/contact/geometry.hpp>

#include <cmath>

namespace pebble::contact::detail {

/// Brings xi into the tangent plane of n, keeping its length: the contact frame turns with the
/// bodies, and a spring left out of the plane would push along the normal.
inline void rotate_into_tangent_plane(vec3& xi, const vec3& n) noexcept {
  const double before = xi.squaredNorm();
  if (before == 0) return;
  const double along = xi.dot(n);
  xi -= along * n;
  // The length is restored by sqrt(before / after) = (1 - s)^(-1/2), s = along^2 / before the
  // share of xi that left the plane. The plane turns little per step: below s = 1e-4 the series
  // to s^4 equals the root to round-off, without the square root.
  const double s = along * along / before;
  if (s < 1e-4) {
    xi *= 1 + s * (1.0 / 2 + s * (3.0 / 8 + s * (5.0 / 16 + s * (35.0 / 128))));
  } else {
    const double after = xi.squaredNorm();
    if (after > 0) xi *= std::sqrt(before / after);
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
inline vec3 spring_force(tangential_spring& spring, const geometry& g, double stiffness,
                         const vec3& damping, double friction_limit) noexcept {
  vec3& xi = spring.displacement;
  rotate_into_tangent_plane(xi, g.normal);
  xi += g.tangential_increment;
  vec3 f = damping - stiffness * xi;
  const double f2 = f.squaredNorm();
  if (f2 > friction_limit * friction_limit) {
    f *= friction_limit / std::sqrt(f2);
    xi = f * (-1 / stiffness);
  }
  return f;
}

}  // namespace pebble::contact::detail
