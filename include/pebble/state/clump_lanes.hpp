#pragma once
// The clump body pass in lanes (core/lanes.hpp): clump_bodies::advance on `width` bodies at a
// time, for bundles with vector_contacts (config.hpp).
//
// The kicks and the drift are component-wise and run on the packed batches of the bodies'
// vectors (state/packed_lanes.hpp), as the spheres' do. The frame (the rotation matrix of a
// general clump's quaternion, or an axisymmetric clump's axis) and w = I^-1 L need one body per
// lane: the orientations and the angular momenta are de-interleaved by fixed shuffles, the
// inverse inertia of each body's class is copied into lanes, and the frame and both angular
// velocities (at the half step for the drift, at the full step) are computed by the traits'
// own templates (state/clump_traits.hpp). The elements are then placed body by body from the
// frame the lanes computed, by the scalar pass's place_elements: a body's elements differ in
// number and offset from one clump type to the next, and in lanes the elements' offsets,
// positions and reference positions would have to be moved in and out of lanes by about as
// many operations, counted by hand, as the placement's arithmetic takes (not built).
//
// Every value receives the scalar pass's operations in its order, so in a build without fused
// multiply-adds the two agree to the bit (tests/laws/lanes.cpp). The finiteness checksum is
// summed lane-wise (only whether it is finite is used). A range's last bodies that fill no
// batch take the scalar pass. The turn is the rotation scheme's (clump_bodies::turn), which
// already interleaves eight bodies where the scheme can.
#include <pebble/core/index_range.hpp>
#include <pebble/core/inline.hpp>
#include <pebble/core/lanes.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/shape/axisymmetric_clump.hpp>
#include <pebble/shape/clump.hpp>
#include <pebble/state/clump_bodies.hpp>
#include <pebble/state/packed_lanes.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pebble::state {

#if PEBBLE_HAS_LANES
namespace clump_lanes {

using packed_lanes::batch;
using packed_lanes::width;
using lanes_vector = lane_vec3<batch>;

/// What the lanes need of a clump shape's orientation: its frame, one body per lane; the class
/// inverse inertia in lanes; and the scalar frame of one lane, for placing the elements.
template <class Shape>
struct orientation_lanes;

template <>
struct orientation_lanes<shape::axisymmetric_clump> {
  using traits = clump_traits<shape::axisymmetric_clump>;
  using frame = lanes_vector;  // the axis
  struct inverse_inertia {
    batch axial, transverse;
  };
  /// Doubles per lane kept for the scalar placement: none is needed, it reads the axis itself
  /// (one, as an array cannot be empty).
  static constexpr std::size_t kept = 1;

  static frame frame_of(const std::vector<vec3>& axes, std::uint32_t i) noexcept {
    return packed_lanes::vectors(packed_lanes::packed::load(axes, i));
  }
  template <class Bodies>
  static inverse_inertia inverse_of(const Bodies& bodies, std::uint32_t i) noexcept {
    alignas(64) double axial[width], transverse[width];
    for (std::size_t l = 0; l < width; ++l) {
      const auto& inv = bodies.inverse_inertia(i + static_cast<std::uint32_t>(l));
      axial[l] = inv.axial;
      transverse[l] = inv.transverse;
    }
    return {batch::load_aligned(axial), batch::load_aligned(transverse)};
  }
  static void keep(const frame&, double*) noexcept {}
  static const traits::frame& frame_of_lane(const double*, std::size_t,
                                            const traits::orientation& axis) noexcept {
    return axis;
  }
};

template <>
struct orientation_lanes<shape::clump> {
  using traits = clump_traits<shape::clump>;
  using frame = traits::rotation_of<batch>;
  using inverse_inertia = lanes_vector;
  static constexpr std::size_t kept = 9;  // the matrix

  /// Eigen stores a quaternion as (x, y, z, w).
  static frame frame_of(const std::vector<traits::orientation>& q, std::uint32_t i) noexcept {
    packed_lanes::packed_records<4> p = packed_lanes::packed_records<4>::load(q[i].coeffs().data());
    return traits::rotation_from(packed_lanes::component<3>(p), packed_lanes::component<0>(p),
                                 packed_lanes::component<1>(p), packed_lanes::component<2>(p));
  }
  template <class Bodies>
  static inverse_inertia inverse_of(const Bodies& bodies, std::uint32_t i) noexcept {
    alignas(64) double inv[3][width];
    for (std::size_t l = 0; l < width; ++l) {
      const vec3& of_body = bodies.inverse_inertia(i + static_cast<std::uint32_t>(l));
      for (int k = 0; k < 3; ++k) inv[k][l] = of_body[k];
    }
    return {
        {batch::load_aligned(inv[0]), batch::load_aligned(inv[1]), batch::load_aligned(inv[2])}};
  }
  /// Entry (a, b) of the matrix, lane l, at kept[(3 a + b) width + l].
  static void keep(const frame& f, double* kept_matrix) noexcept {
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) f.m[a][b].store_aligned(kept_matrix + (3 * a + b) * width);
  }
  static traits::frame frame_of_lane(const double* kept_matrix, std::size_t l,
                                     const traits::orientation&) noexcept {
    traits::frame f;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) f(a, b) = kept_matrix[(3 * a + b) * width + l];
    return f;
  }
};

}  // namespace clump_lanes

/// clump_bodies::advance_turned on the `width` bodies from i on: their largest squared element
/// displacement goes into `largest`, and their velocities and momenta are summed into
/// `checksum`.
template <class Shape, class Rotation, bool Keep>
PEBBLE_HOT void advance_turned_in_lanes(clump_bodies<Shape, Rotation, Keep>& bodies,
                                        std::uint32_t i, double before, double drift_time,
                                        double after, const packed_lanes::packed& gravity,
                                        const std::vector<vec3>& reference, double& largest,
                                        packed_lanes::batch& checksum) noexcept {
  using namespace packed_lanes;
  using form = clump_lanes::orientation_lanes<Shape>;
  using traits = typename clump_bodies<Shape, Rotation, Keep>::traits;
  // Aggregate locals not const: core/lanes.hpp, "Locals that are not const".
  packed inverse_mass = spread_scalars(bodies.inverse_mass, i);
  packed force = packed::load(bodies.force, i), torque = packed::load(bodies.torque, i);
  packed position = packed::load(bodies.position, i), velocity = packed::load(bodies.velocity, i);
  packed half_momentum = packed::load(bodies.angular_momentum, i);
  packed half, momentum;
  for (std::size_t k = 0; k < 3; ++k) {
    batch a = gravity.c[k] + inverse_mass.c[k] * force.c[k];
    half.c[k] = velocity.c[k] + before * a;
    position.c[k] += drift_time * half.c[k];
    velocity.c[k] = half.c[k] + after * a;
    momentum.c[k] = half_momentum.c[k] + after * torque.c[k];
    checksum += velocity.c[k] + momentum.c[k];
  }
  position.store(bodies.position, i);
  velocity.store(bodies.velocity, i);
  momentum.store(bodies.angular_momentum, i);

  typename form::frame frame = form::frame_of(bodies.orientation, i);
  typename form::inverse_inertia inv = form::inverse_of(bodies, i);
  clump_lanes::lanes_vector spin = traits::velocity_in(frame, vectors(momentum), inv);
  alignas(64) double kept[form::kept * width], w[3][width], drift_w[3][width];
  form::keep(frame, kept);
  for (int k = 0; k < 3; ++k) spin.c[k].store_aligned(w[k]);
  if constexpr (clump_bodies<Shape, Rotation, Keep>::separate_drift) {
    clump_lanes::lanes_vector drift_spin = traits::velocity_in(frame, vectors(half_momentum), inv);
    for (int k = 0; k < 3; ++k) drift_spin.c[k].store_aligned(drift_w[k]);
    half.store(bodies.drifted.velocity, i);
  }
  // Body by body, from what the lanes computed (stored whole and read in parts, which the
  // stores forward).
  for (std::size_t l = 0; l < width; ++l) {
    const std::uint32_t b = i + static_cast<std::uint32_t>(l);
    if constexpr (clump_bodies<Shape, Rotation, Keep>::separate_drift) {
      vec3& drift_spin_of_body = bodies.drifted.angular_velocity[b];
      for (Eigen::Index k = 0; k < 3; ++k) drift_spin_of_body[k] = drift_w[k][l];
    }
    vec3& spin_of_body = bodies.angular_velocity[b];
    for (Eigen::Index k = 0; k < 3; ++k) spin_of_body[k] = w[k][l];
    bodies.place_elements(b, bodies.position[b],
                          form::frame_of_lane(kept, l, bodies.orientation[b]),
                          [&, from = reference.data()](std::uint32_t e, const vec3& placed) {
                            largest = std::max(largest, (placed - from[e]).squaredNorm());
                          });
  }
}

/// clump_bodies::advance over r, the part after the turn `width` bodies at a time.
template <class Shape, class Rotation, bool Keep>
PEBBLE_HOT typename clump_bodies<Shape, Rotation, Keep>::advance_report advance_in_lanes(
    clump_bodies<Shape, Rotation, Keep>& bodies, double before, double drift_time, double after,
    const vec3& gravity, const std::vector<vec3>& reference, index_range r) noexcept {
  using namespace packed_lanes;
  std::uint32_t i = r.first;
  for (; i + width <= r.last; i += width) {
    packed momentum = packed::load(bodies.angular_momentum, i);
    packed torque = packed::load(bodies.torque, i);
    for (std::size_t k = 0; k < 3; ++k) momentum.c[k] += before * torque.c[k];
    momentum.store(bodies.angular_momentum, i);
  }
  bodies.kick_spin(before, {i, r.last});
  bodies.turn(drift_time, r);
  packed g = repeated(gravity);
  batch checksum(0.0);
  double largest = 0;
  for (i = r.first; i + width <= r.last; i += width)
    advance_turned_in_lanes(bodies, i, before, drift_time, after, g, reference, largest, checksum);
  typename clump_bodies<Shape, Rotation, Keep>::advance_report report{
      largest, std::isfinite(xsimd::hadd(checksum)) && std::isfinite(largest)};
  if (i < r.last)
    report.merge(bodies.advance_turned(before, drift_time, after, gravity, reference, {i, r.last}));
  return report;
}
#endif

}  // namespace pebble::state
