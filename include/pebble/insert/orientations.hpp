#pragma once
// Uniformly distributed orientations for inserted clumps: a unit axis uniform on the sphere (the
// axis of an axisymmetric clump) and a rotation uniform over SO(3) (a general clump's
// quaternion). Both normalise independent standard normal deviates, which are isotropic in 3
// and 4 dimensions (Muller 1959; Shoemake 1992 for the quaternion), and so are reproducible from
// the random_stream's seed.
#include <pebble/core/vec3.hpp>
#include <pebble/insert/random_stream.hpp>

#include <Eigen/Geometry>

#include <type_traits>

namespace pebble::insert {

inline vec3 random_axis(random_stream& random) {
  while (true) {
    const vec3 v(random.normal(), random.normal(), random.normal());
    if (const double n = v.norm(); n > 1e-12) return v / n;
  }
}

inline Eigen::Quaterniond random_rotation(random_stream& random) {
  while (true) {
    Eigen::Quaterniond q(random.normal(), random.normal(), random.normal(), random.normal());
    if (const double n = q.norm(); n > 1e-12) return Eigen::Quaterniond(q.coeffs() / n);
  }
}

/// A random orientation of the kind `Orientation` (vec3: an axis; quaternion: a rotation).
template <class Orientation>
Orientation random_orientation(random_stream& random) {
  if constexpr (std::is_same_v<Orientation, vec3>)
    return random_axis(random);
  else
    return random_rotation(random);
}

}  // namespace pebble::insert
