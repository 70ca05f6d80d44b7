#pragma once
// Structure-of-arrays state of sphere bodies. A sphere is its own single element, so the element
// accessors the contact loops use are the body arrays themselves, with no indirection.
#include <pebble/core/index_range.hpp>
#include <pebble/core/inline.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/shape/sphere.hpp>
#include <pebble/state/body_store.hpp>
#include <pebble/state/reorder.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pebble::state {

/// Forces of the previous evaluation, kept only for integrators that correct with them.
template <bool Keep>
struct previous_loads {
  std::vector<vec3> force, torque;

  template <class Archive>
  void persist(Archive& a) {
    a(force, torque);
  }
};
template <>
struct previous_loads<false> {};

/// One body's v and w in the last drift, as checkpoints store them.
struct drift_motion {
  vec3 velocity, angular_velocity;
};
/// The bodies' drift velocities, by body index (none without separate drift).
struct drift_view {
  const vec3* velocity = nullptr;
  const vec3* angular_velocity = nullptr;
};

/// The velocities of the last drift, kept only by integrators that predict the velocities at
/// which loads are evaluated (those that keep the previous loads): the contact springs advance
/// with the velocities that moved the positions, not the predicted ones. Other integrators
/// drift with the velocities they evaluate at. v and w are arrays of their own, as the bodies'
/// velocities are, so that the body passes in lanes store them as packed batches
/// (state/sphere_lanes.hpp).
template <bool Keep>
struct drift_velocities {
  std::vector<vec3> velocity, angular_velocity;

  /// Checkpoints hold each body's v and w side by side (the layout before the two arrays).
  template <class Archive>
  void persist(Archive& a) {
    std::vector<drift_motion> motion;
    if constexpr (!Archive::loading) {
      motion.resize(velocity.size());
      for (std::size_t i = 0; i < motion.size(); ++i)
        motion[i] = {velocity[i], angular_velocity[i]};
    }
    a(motion);
    if constexpr (Archive::loading) {
      velocity.resize(motion.size());
      angular_velocity.resize(motion.size());
      for (std::size_t i = 0; i < motion.size(); ++i) {
        velocity[i] = motion[i].velocity;
        angular_velocity[i] = motion[i].angular_velocity;
      }
    }
  }

  void record(std::uint32_t i, const vec3& v, const vec3& w) noexcept {
    velocity[i] = v;
    angular_velocity[i] = w;
  }
  /// What a contact reads of its bodies' drift velocities.
  drift_view view() const noexcept { return {velocity.data(), angular_velocity.data()}; }
};
template <>
struct drift_velocities<false> {};

/// Re-stores the loads (and the previous ones and the drift velocities, if kept) in the order
/// old_of_new.
template <bool Keep>
void reorder_loads(const std::vector<std::uint32_t>& old_of_new, std::vector<vec3>& force,
                   std::vector<vec3>& torque, previous_loads<Keep>& previous,
                   drift_velocities<Keep>& drifted) {
  reorder(old_of_new, force, torque);
  if constexpr (Keep)
    reorder(old_of_new, previous.force, previous.torque, drifted.velocity,
            drifted.angular_velocity);
}

/// A new body's loads start at zero; its drift velocities are its velocities.
template <bool Keep>
void add_loads(std::vector<vec3>& force, std::vector<vec3>& torque, previous_loads<Keep>& previous,
               drift_velocities<Keep>& drifted, const vec3& v, const vec3& w) {
  force.push_back(vec3::Zero());
  torque.push_back(vec3::Zero());
  if constexpr (Keep) {
    previous.force.push_back(vec3::Zero());
    previous.torque.push_back(vec3::Zero());
    drifted.velocity.push_back(v);
    drifted.angular_velocity.push_back(w);
  }
}

/// Starts a load evaluation: keeps the last loads if asked (the arrays are swapped, so the
/// current ones then hold stale values until zeroed or overwritten).
template <bool Keep>
void keep_previous_loads(std::vector<vec3>& force, std::vector<vec3>& torque,
                         previous_loads<Keep>& previous) noexcept {
  if constexpr (Keep) {
    force.swap(previous.force);
    torque.swap(previous.torque);
  }
}

PEBBLE_HOT inline void zero_loads(vec3* force, vec3* torque, index_range r) noexcept {
  for (std::uint32_t i = r.first; i < r.last; ++i) {
    force[i].setZero();
    torque[i].setZero();
  }
}

template <bool KeepPreviousLoads>
struct sphere_bodies {
  std::vector<vec3> position, velocity, angular_velocity;
  std::vector<vec3> force, torque;  ///< contact loads of the last evaluation (gravity excluded)
  [[no_unique_address]] previous_loads<KeepPreviousLoads> previous;
  [[no_unique_address]] drift_velocities<KeepPreviousLoads> drifted;
  std::vector<double> radius, inverse_mass, inverse_inertia;
  std::vector<std::uint32_t> material;

  static constexpr bool has_orientation = false;
  /// Whether the drift velocities are kept apart from the velocities (see drift_velocities).
  static constexpr bool separate_drift = KeepPreviousLoads;

  /// Writes or reads the bodies (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(position, velocity, angular_velocity, force, torque, previous, drifted, radius, inverse_mass,
      inverse_inertia, material);
    const std::size_t n = position.size();
    bool same = velocity.size() == n && angular_velocity.size() == n && force.size() == n &&
                torque.size() == n && radius.size() == n && inverse_mass.size() == n &&
                inverse_inertia.size() == n && material.size() == n;
    if constexpr (KeepPreviousLoads)
      same = same && previous.force.size() == n && previous.torque.size() == n &&
             drifted.velocity.size() == n && drifted.angular_velocity.size() == n;
    a.require(same, "the spheres' arrays differ in length");
  }

  std::size_t size() const noexcept { return position.size(); }
  index_range all() const noexcept { return {0, static_cast<std::uint32_t>(size())}; }

  void push_back(const vec3& x, const vec3& v, const vec3& w, double r, double mass, double inertia,
                 std::uint32_t mat) {
    position.push_back(x);
    velocity.push_back(v);
    angular_velocity.push_back(w);
    add_loads(force, torque, previous, drifted, v, w);
    radius.push_back(r);
    inverse_mass.push_back(1 / mass);
    inverse_inertia.push_back(1 / inertia);
    material.push_back(mat);
  }

  /// Stores the bodies in a new order: body k is the old body old_of_new[k]. A sphere is its
  /// element, so the elements move the same way.
  void reorder(const std::vector<std::uint32_t>& old_of_new,
               std::vector<std::uint32_t>& element_old_of_new) {
    state::reorder(old_of_new, position, velocity, angular_velocity, radius, inverse_mass,
                   inverse_inertia, material);
    reorder_loads(old_of_new, force, torque, previous, drifted);
    element_old_of_new = old_of_new;
  }

  // Element view used by the neighbour search and the contact loops.
  std::size_t element_count() const noexcept { return size(); }
  const std::vector<vec3>& element_positions() const noexcept { return position; }
  const std::vector<double>& element_radii() const noexcept { return radius; }
  static constexpr std::uint32_t body_of(std::uint32_t element) noexcept { return element; }
  /// First element of body b; b = size() gives element_count().
  static constexpr std::uint32_t first_element(std::uint32_t b) noexcept { return b; }
  /// 1/I about any axis through the centre, used to bound rolling torques.
  double rolling_inverse_inertia(std::uint32_t body) const noexcept {
    return inverse_inertia[body];
  }

  double mass(std::uint32_t b) const noexcept { return 1 / inverse_mass[b]; }
  double moment_of_inertia(std::uint32_t b) const noexcept { return 1 / inverse_inertia[b]; }

  /// The velocities that moved the positions in the last drift (kept when separate_drift).
  drift_view drift_motions() const noexcept requires separate_drift { return drifted.view(); }

  const vec3& angular_velocity_of(std::uint32_t b) const noexcept { return angular_velocity[b]; }
  void refresh_angular_velocities() noexcept {}  // w is the state itself
  void set_angular_velocity(std::uint32_t b, const vec3& w) noexcept { angular_velocity[b] = w; }
  void set_position(std::uint32_t b, const vec3& x) noexcept { position[b] = x; }
  double rotational_energy(std::uint32_t b) const noexcept {
    return 0.5 * angular_velocity[b].squaredNorm() / inverse_inertia[b];
  }
  vec3 spin_momentum(std::uint32_t b) const noexcept {
    return angular_velocity[b] / inverse_inertia[b];
  }
  /// Mean angular velocity over the kick of duration h just applied.
  vec3 mean_angular_velocity(std::uint32_t b, double h) const noexcept {
    return angular_velocity[b] - 0.5 * h * inverse_inertia[b] * torque[b];
  }

  /// v += h (a_gravity + F/m), w += h T/I.
  PEBBLE_HOT void kick(double h, const vec3& gravity, index_range r) noexcept {
    for (std::uint32_t i = r.first; i < r.last; ++i) {
      velocity[i] += h * (gravity + inverse_mass[i] * force[i]);
      angular_velocity[i] += h * inverse_inertia[i] * torque[i];
    }
  }

  /// v += h (F - F_previous)/m, w += h (T - T_previous)/I: turns a kick taken with the previous
  /// loads into one taken with the current loads.
  PEBBLE_HOT void kick_correction(double h, index_range r) noexcept requires KeepPreviousLoads {
    for (std::uint32_t i = r.first; i < r.last; ++i) {
      velocity[i] += h * inverse_mass[i] * (force[i] - previous.force[i]);
      angular_velocity[i] += h * inverse_inertia[i] * (torque[i] - previous.torque[i]);
    }
  }

  void drift(double h, index_range r) noexcept {
    for (std::uint32_t i = r.first; i < r.last; ++i) {
      position[i] += h * velocity[i];
      if constexpr (separate_drift) {
        drifted.record(i, velocity[i], angular_velocity[i]);
      }
    }
  }

  /// What advance() learnt on its pass: the largest squared displacement from `reference` and
  /// whether every velocity is finite.
  struct advance_report {
    double largest_displacement2 = 0;
    bool finite = true;

    /// The report of two passes over disjoint ranges.
    void merge(const advance_report& other) noexcept {
      largest_displacement2 = std::max(largest_displacement2, other.largest_displacement2);
      finite = finite && other.finite;
    }
  };

  /// kick(before), drift(drift), kick(after) in one pass over the arrays, measuring the
  /// displacement from the neighbour list's reference positions on the way.
  PEBBLE_HOT advance_report advance(double before, double drift_time, double after,
                                    const vec3& gravity, const std::vector<vec3>& reference,
                                    index_range r) noexcept {
    return correct_and_advance<false>(0.0, before, drift_time, after, gravity, reference, r);
  }
  /// With Corrected, kick_correction(correction) and then advance, body by body in one pass:
  /// the operations of the two passes in their order, without reading the state twice.
  template <bool Corrected>
  PEBBLE_HOT advance_report correct_and_advance(double correction, double before, double drift_time,
                                                double after, const vec3& gravity,
                                                const std::vector<vec3>& reference,
                                                index_range r) noexcept
      requires(KeepPreviousLoads || !Corrected) {
    double largest = 0, checksum = 0;
    const double spin_time = before + after;  // a sphere's orientation is not tracked
    for (std::uint32_t i = r.first; i < r.last; ++i) {
      if constexpr (Corrected) {
        velocity[i] += correction * inverse_mass[i] * (force[i] - previous.force[i]);
        angular_velocity[i] += correction * inverse_inertia[i] * (torque[i] - previous.torque[i]);
      }
      const vec3 a = gravity + inverse_mass[i] * force[i];
      const vec3 v = velocity[i] + before * a;
      position[i] += drift_time * v;
      velocity[i] = v + after * a;
      if constexpr (separate_drift) {
        const vec3 alpha = inverse_inertia[i] * torque[i];
        drifted.record(i, v, angular_velocity[i] + before * alpha);
        angular_velocity[i] += spin_time * alpha;
      } else {
        angular_velocity[i] += spin_time * inverse_inertia[i] * torque[i];
      }
      largest = std::max(largest, (position[i] - reference[i]).squaredNorm());
      checksum += velocity[i].sum() + angular_velocity[i].sum();
    }
    return {largest, std::isfinite(checksum) && std::isfinite(largest)};
  }

  void keep_previous_loads() noexcept { state::keep_previous_loads(force, torque, previous); }
};

template <class Rotation, bool KeepPreviousLoads>
struct body_store_for<shape::sphere, Rotation, KeepPreviousLoads> {
  using type = sphere_bodies<KeepPreviousLoads>;
};

}  // namespace pebble::state
