#pragma once
// Structure-of-arrays state of clump bodies (Favier axisymmetric clumps or general clumps). A
// clump type (element layout and mass properties per unit density) is stored once; each body
// holds its state (centre of mass, velocity, angular momentum in the space frame, orientation)
// and the index of its class (type and material). Element world positions are kept in their own
// contiguous arrays for the neighbour search and the contact loops, updated after every drift.
// Kicks change the angular momentum L; the angular velocity w = I^-1 L is derived from it.
#include <pebble/core/error.hpp>
#include <pebble/core/inline.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/integrate/rotation/concept.hpp>
#include <pebble/integrate/rotation/inertia.hpp>
#include <pebble/shape/axisymmetric_clump.hpp>
#include <pebble/shape/clump.hpp>
#include <pebble/state/body_store.hpp>
#include <pebble/state/clump_traits.hpp>
#include <pebble/state/sphere_bodies.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace pebble::state {

namespace rotation = pebble::integrate::rotation;

/// Whether Rotation can turn the orientation of Shape, with the sentence that says what it lacks.
template <class Shape, class Rotation>
constexpr bool check_rotation_for() {
  static_assert(rotation::RotationScheme<Rotation>,
                "Config::rotation must be a rotation scheme: name, order and a drift(...) for an "
                "axis or a quaternion (integrate/rotation/concept.hpp)");
  if constexpr (std::is_same_v<Shape, shape::axisymmetric_clump>)
    static_assert(rotation::DriftsAxis<Rotation>,
                  "this rotation scheme cannot turn the axis of an axisymmetric clump (it needs "
                  "drift(axis, L, axial_inverse_inertia, h))");
  else
    static_assert(rotation::DriftsQuaternion<Rotation>,
                  "this rotation scheme cannot turn a general clump (it needs drift(quaternion, L, "
                  "inverse principal inertia, h))");
  return true;
}

template <class Shape, class Rotation, bool KeepPreviousLoads>
struct clump_bodies {
  static_assert(check_rotation_for<Shape, Rotation>());
  using traits = clump_traits<Shape>;
  using orientation_type = typename traits::orientation;
  using inverse_inertia_type = typename traits::inverse_inertia;
  static constexpr bool has_orientation = true;
  /// Whether the drift velocities are kept apart from the velocities (see drift_velocities).
  static constexpr bool separate_drift = KeepPreviousLoads;

  /// A clump type: its shape and the layout derived from it.
  struct type_record {
    Shape shape;
    std::vector<typename traits::offset> offsets;
    std::vector<double> radii;
  };
  /// A type in a material: what the kicks and the contact loops need.
  struct class_record {
    std::uint32_t type;
    std::uint32_t material;
    double inverse_mass;
    inverse_inertia_type inverse_inertia;
    double rolling_inverse_inertia;  ///< largest principal 1/I, a bound for rolling models
  };

  // Bodies. angular_velocity is w = I^-1 L as the last load evaluation saw it (the contact loops
  // read it); the correction kick after an evaluation does not refresh it, so the current value
  // is angular_velocity_of(b).
  std::vector<vec3> position, velocity, angular_momentum, angular_velocity;
  std::vector<orientation_type> orientation;
  std::vector<vec3> force, torque;
  [[no_unique_address]] previous_loads<KeepPreviousLoads> previous;
  /// v and w of the last drift: w = I^-1 L at the half-step momentum in the orientation the
  /// turn reached (the turn itself keeps L, not w).
  [[no_unique_address]] drift_velocities<KeepPreviousLoads> drifted;
  std::vector<double> inverse_mass;  ///< a copy of the class's, read in the contact loop
  std::vector<std::uint32_t> material, body_class, element_begin{0};
  // Elements.
  std::vector<vec3> element_position;
  std::vector<double> element_radius;
  std::vector<std::uint32_t> element_body;
  // Shared descriptions.
  std::vector<type_record> types;
  std::vector<class_record> classes;
  /// Types by a digest of name and volume, so that interning stays cheap when a size
  /// distribution makes every body's (scaled) type a new one.
  std::unordered_multimap<std::size_t, std::uint32_t> type_of_digest;
  std::unordered_map<std::uint64_t, std::uint32_t> class_of_type_and_material;

  /// Writes or reads the bodies, their elements and the types and classes (checkpoints:
  /// core/archive.hpp); reading rebuilds the lookups of types and classes and checks that the
  /// arrays fit together.
  template <class Archive>
  void persist(Archive& a) {
    a(position, velocity, angular_momentum, angular_velocity, orientation, force, torque, previous,
      drifted, inverse_mass, material, body_class, element_begin, element_position, element_radius,
      element_body, classes);
    std::uint64_t type_count = types.size();
    a(type_count);
    if constexpr (Archive::loading) {
      types.clear();
      for (std::uint64_t k = 0; k < type_count; ++k) {
        type_record t{Shape(pebble::detail::restoring), {}, {}};
        a(t.shape, t.offsets, t.radii);
        types.push_back(std::move(t));
      }
      check_restored(a);
      type_of_digest.clear();
      class_of_type_and_material.clear();
      for (std::uint32_t t = 0; t < types.size(); ++t)
        type_of_digest.emplace(digest_of(types[t].shape), t);
      for (std::uint32_t c = 0; c < classes.size(); ++c)
        class_of_type_and_material.emplace(
            std::uint64_t{classes[c].type} << 32 | classes[c].material, c);
    } else {
      for (type_record& t : types) a(t.shape, t.offsets, t.radii);
    }
  }

  std::size_t size() const noexcept { return position.size(); }
  index_range all() const noexcept { return {0, static_cast<std::uint32_t>(size())}; }
  std::size_t element_count() const noexcept { return element_position.size(); }
  const std::vector<vec3>& element_positions() const noexcept { return element_position; }
  const std::vector<double>& element_radii() const noexcept { return element_radius; }
  std::uint32_t body_of(std::uint32_t e) const noexcept { return element_body[e]; }
  /// First element of body b; b = size() gives element_count().
  std::uint32_t first_element(std::uint32_t b) const noexcept { return element_begin[b]; }
  double mass(std::uint32_t b) const noexcept { return 1 / inverse_mass[b]; }
  double rolling_inverse_inertia(std::uint32_t b) const noexcept {
    return classes[body_class[b]].rolling_inverse_inertia;
  }
  const inverse_inertia_type& inverse_inertia(std::uint32_t b) const noexcept {
    return classes[body_class[b]].inverse_inertia;
  }

  /// The unit orientation along `o` (throws invalid_parameter naming `where` for a bad one).
  static orientation_type normalised_orientation(const std::string& where,
                                                 const orientation_type& o) {
    return traits::normalised(where, o);
  }

  /// Centres and radii of the elements of `shape` placed at `centre` with orientation `o`.
  static std::vector<std::pair<vec3, double>> element_spheres(const Shape& shape,
                                                              const vec3& centre,
                                                              const orientation_type& o) {
    std::vector<std::pair<vec3, double>> out;
    const auto offsets = traits::offsets(shape);
    const auto radii = traits::radii(shape);
    for (std::size_t k = 0; k < offsets.size(); ++k)
      out.emplace_back(traits::place(centre, o, offsets[k]), radii[k]);
    return out;
  }

  /// The class of `shape` in a material of `density`, adding type and class when new.
  std::uint32_t intern(const Shape& shape, std::uint32_t mat, double density) {
    const std::size_t digest = digest_of(shape);
    auto type = static_cast<std::uint32_t>(types.size());
    for (auto [it, end] = type_of_digest.equal_range(digest); it != end; ++it)
      if (types[it->second].shape == shape) type = it->second;
    if (type == types.size()) {
      types.push_back({shape, traits::offsets(shape), traits::radii(shape)});
      type_of_digest.emplace(digest, type);
    }
    const std::uint64_t key = std::uint64_t{type} << 32 | mat;
    if (const auto known = class_of_type_and_material.find(key);
        known != class_of_type_and_material.end())
      return known->second;
    const auto inv = traits::inverse(shape, density);
    classes.push_back({type, mat, 1 / shape.mass(density), inv, traits::largest(inv)});
    const auto added = static_cast<std::uint32_t>(classes.size() - 1);
    class_of_type_and_material.emplace(key, added);
    return added;
  }

  void push_back(std::uint32_t cls, const vec3& x, const orientation_type& o, const vec3& v,
                 const vec3& w) {
    const class_record& c = classes[cls];
    position.push_back(x);
    velocity.push_back(v);
    orientation.push_back(o);
    angular_momentum.push_back(traits::momentum(o, w, c.inverse_inertia));
    angular_velocity.push_back(w);
    add_loads(force, torque, previous, drifted, v, w);
    inverse_mass.push_back(c.inverse_mass);
    material.push_back(c.material);
    body_class.push_back(cls);
    const auto body = static_cast<std::uint32_t>(size() - 1);
    for (double r : types[c.type].radii) {
      element_position.push_back(vec3::Zero());
      element_radius.push_back(r);
      element_body.push_back(body);
    }
    element_begin.push_back(static_cast<std::uint32_t>(element_position.size()));
    place_elements(body);
  }

  /// Stores the bodies in a new order: body k is the old body old_of_new[k], its elements
  /// together in their old order; element_old_of_new receives where each element came from.
  void reorder(const std::vector<std::uint32_t>& old_of_new,
               std::vector<std::uint32_t>& element_old_of_new) {
    element_old_of_new.clear();
    std::vector<std::uint32_t> begin{0};
    for (std::uint32_t old : old_of_new) {
      for (std::uint32_t e = element_begin[old]; e < element_begin[old + 1]; ++e)
        element_old_of_new.push_back(e);
      begin.push_back(static_cast<std::uint32_t>(element_old_of_new.size()));
    }
    state::reorder(old_of_new, position, velocity, angular_momentum, angular_velocity, orientation,
                   inverse_mass, material, body_class);
    reorder_loads(old_of_new, force, torque, previous, drifted);
    state::reorder(element_old_of_new, element_position, element_radius);
    element_begin.swap(begin);
    for (std::uint32_t b = 0; b < size(); ++b)
      for (std::uint32_t e = element_begin[b]; e < element_begin[b + 1]; ++e) element_body[e] = b;
  }

  /// World positions of a body's elements from its centre and orientation.
  void place_elements(std::uint32_t b) noexcept {
    place_elements(b, position[b], traits::frame_of(orientation[b]),
                   [](std::uint32_t, const vec3&) {});
  }
  /// The same from centre x and frame f, calling placed(e, position) for each element e.
  template <class Placed>
  void place_elements(std::uint32_t b, const vec3& x, const typename traits::frame& f,
                      Placed&& placed) noexcept {
    // The arrays are read through locals: Eigen's stores may alias anything, so a vector's data
    // pointer or bound read in the loop was read again after every store (the clump scene of
    // bench/lammps/ ran 3 % slower).
    const typename traits::offset* offset = types[classes[body_class[b]].type].offsets.data();
    vec3* positions = element_position.data();
    const std::uint32_t last = element_begin[b + 1];
    for (std::uint32_t e = element_begin[b]; e < last; ++e, ++offset) {
      vec3 p = traits::place_in(x, f, *offset);
      positions[e] = p;
      placed(e, p);
    }
  }

  /// The velocities that moved the positions in the last drift (kept when separate_drift).
  drift_view drift_motions() const noexcept requires separate_drift { return drifted.view(); }

  vec3 angular_velocity_of(std::uint32_t b) const noexcept {
    return rotation::angular_velocity(orientation[b], angular_momentum[b], inverse_inertia(b));
  }
  void set_angular_velocity(std::uint32_t b, const vec3& w) {
    angular_momentum[b] = traits::momentum(orientation[b], w, inverse_inertia(b));
    angular_velocity[b] = angular_velocity_of(b);
  }
  void set_position(std::uint32_t b, const vec3& x) {
    position[b] = x;
    place_elements(b);
  }

  /// Derives w from L for every body (before a load evaluation that no move preceded).
  void refresh_angular_velocities() noexcept {
    for (std::uint32_t b = 0; b < size(); ++b) angular_velocity[b] = angular_velocity_of(b);
  }
  double rotational_energy(std::uint32_t b) const noexcept {
    return 0.5 * angular_momentum[b].dot(angular_velocity_of(b));
  }
  const vec3& spin_momentum(std::uint32_t b) const noexcept { return angular_momentum[b]; }
  /// Mean angular velocity over the kick of duration h just applied: I^-1 (L - h T / 2).
  vec3 mean_angular_velocity(std::uint32_t b, double h) const noexcept {
    return rotation::angular_velocity(
        orientation[b], vec3(angular_momentum[b] - 0.5 * h * torque[b]), inverse_inertia(b));
  }

  PEBBLE_HOT void kick(double h, const vec3& gravity, index_range r) noexcept {
    for (std::uint32_t i = r.first; i < r.last; ++i) {
      velocity[i] += h * (gravity + inverse_mass[i] * force[i]);
      angular_momentum[i] += h * torque[i];
      angular_velocity[i] = angular_velocity_of(i);
    }
  }

  /// Completes the kick with the new loads. w is not derived here: the next move that precedes
  /// a load evaluation derives it, and readers ask angular_velocity_of.
  PEBBLE_HOT void kick_correction(double h, index_range r) noexcept requires KeepPreviousLoads {
    for (std::uint32_t i = r.first; i < r.last; ++i) {
      velocity[i] += h * inverse_mass[i] * (force[i] - previous.force[i]);
      angular_momentum[i] += h * (torque[i] - previous.torque[i]);
    }
  }

  PEBBLE_HOT void drift(double h, index_range r) noexcept {
    turn(h, r);
    for (std::uint32_t b = r.first; b < r.last; ++b) {
      position[b] += h * velocity[b];
      angular_velocity[b] = angular_velocity_of(b);
      if constexpr (separate_drift) {
        drifted.record(b, velocity[b], angular_velocity[b]);
      }
      place_elements(b);
    }
  }

  using advance_report = typename sphere_bodies<KeepPreviousLoads>::advance_report;

  /// kick(before), drift(drift_time), kick(after) in one pass, placing the elements and
  /// measuring their displacement from the neighbour list's reference positions.
  PEBBLE_HOT advance_report advance(double before, double drift_time, double after,
                                    const vec3& gravity, const std::vector<vec3>& reference,
                                    index_range r) noexcept {
    // First the turning at the half-step angular momentum, several bodies at a time where the
    // scheme can interleave them, then everything else. (Taken in blocks of the turn's eight
    // bodies, while their state is in the nearest cache, the pass took 5 % longer.)
    kick_spin(before, r);
    turn(drift_time, r);
    return advance_turned(before, drift_time, after, gravity, reference, r);
  }

  /// The first part of advance: L += h T.
  PEBBLE_HOT void kick_spin(double h, index_range r) noexcept {
    for (std::uint32_t b = r.first; b < r.last; ++b) angular_momentum[b] += h * torque[b];
  }

  /// The rest of advance, after the spin kick and the turn (state/clump_lanes.hpp runs it on
  /// the bodies that fill no batch).
  PEBBLE_HOT advance_report advance_turned(double before, double drift_time, double after,
                                           const vec3& gravity, const std::vector<vec3>& reference,
                                           index_range r) noexcept {
    double largest = 0, checksum = 0;
    // The new state is kept in locals and only stored: read back, a vector stored in parts
    // cannot be forwarded to its load, which stalled this loop.
    for (std::uint32_t b = r.first; b < r.last; ++b) {
      const vec3 a = gravity + inverse_mass[b] * force[b];
      const vec3 half = velocity[b] + before * a;
      const vec3 x = position[b] + drift_time * half, v = half + after * a;
      const vec3 l = angular_momentum[b] + after * torque[b];
      const auto frame = traits::frame_of(orientation[b]);
      if constexpr (separate_drift) {
        drifted.record(b, half,
                       traits::velocity_in(frame, angular_momentum[b], inverse_inertia(b)));
      }
      position[b] = x;
      velocity[b] = v;
      angular_momentum[b] = l;
      angular_velocity[b] = traits::velocity_in(frame, l, inverse_inertia(b));
      place_elements(b, x, frame,
                     [&, from = reference.data()](std::uint32_t e, const vec3& placed) {
                       largest = std::max(largest, (placed - from[e]).squaredNorm());
                     });
      checksum += v.sum() + l.sum();
    }
    return {largest, std::isfinite(checksum) && std::isfinite(largest)};
  }

  /// Turns the bodies of r for h at their current angular momentum, eight at a time where the
  /// scheme offers it (its chains of dependent operations then overlap; measured: the
  /// splitting's cost per body fell from 62 to 33 ns, and with its lanes in vector registers
  /// to 19; docs/benchmarks.md).
  void turn(double h, index_range r) noexcept {
    std::uint32_t b = r.first;
    constexpr int lanes = 8;
    if constexpr (requires(orientation_type * q, const vec3* l, const inverse_inertia_type* i) {
                    Rotation::template drift_lanes<lanes>(q, l, i, h);
                  }) {
      for (; b + lanes <= r.last; b += lanes) {
        inverse_inertia_type inv[lanes];
        for (int l = 0; l < lanes; ++l) inv[l] = inverse_inertia(b + static_cast<std::uint32_t>(l));
        Rotation::template drift_lanes<lanes>(&orientation[b], &angular_momentum[b], inv, h);
      }
    }
    for (; b < r.last; ++b)
      orientation[b] = Rotation::drift(orientation[b], angular_momentum[b], inverse_inertia(b), h);
  }

  void keep_previous_loads() noexcept { state::keep_previous_loads(force, torque, previous); }

 private:
  static std::size_t digest_of(const Shape& shape) {
    return std::hash<std::string>{}(shape.type_name()) ^ std::hash<double>{}(shape.volume());
  }

  /// Refuses restored arrays that do not describe one set of bodies.
  template <class Archive>
  void check_restored(const Archive& a) const {
    const std::size_t n = position.size(), elements = element_position.size();
    bool same = velocity.size() == n && angular_momentum.size() == n &&
                angular_velocity.size() == n && orientation.size() == n && force.size() == n &&
                torque.size() == n && inverse_mass.size() == n && material.size() == n &&
                body_class.size() == n && element_begin.size() == n + 1 &&
                element_radius.size() == elements && element_body.size() == elements;
    if constexpr (KeepPreviousLoads)
      same = same && previous.force.size() == n && previous.torque.size() == n &&
             drifted.velocity.size() == n && drifted.angular_velocity.size() == n;
    a.require(same, "the clumps' arrays differ in length");
    a.require(element_begin.front() == 0 && element_begin.back() == elements,
              "the clumps' element ranges do not cover the elements");
    for (const class_record& c : classes)
      a.require(c.type < types.size(), "a class names a type that does not exist");
    for (const type_record& t : types)
      a.require(t.offsets.size() == t.radii.size(), "a type's offsets and radii differ in count");
    for (std::uint32_t b = 0; b < n; ++b) {
      a.require(body_class[b] < classes.size(), "a clump names a class that does not exist");
      a.require(element_begin[b] <= element_begin[b + 1] &&
                    element_begin[b + 1] - element_begin[b] ==
                        types[classes[body_class[b]].type].radii.size(),
                "a clump's elements do not match its type");
      for (std::uint32_t e = element_begin[b]; e < element_begin[b + 1]; ++e)
        a.require(element_body[e] == b, "an element names another body");
    }
  }
};

template <class Rotation, bool KeepPreviousLoads>
struct body_store_for<shape::axisymmetric_clump, Rotation, KeepPreviousLoads> {
  using type = clump_bodies<shape::axisymmetric_clump, Rotation, KeepPreviousLoads>;
};

template <class Rotation, bool KeepPreviousLoads>
struct body_store_for<shape::clump, Rotation, KeepPreviousLoads> {
  using type = clump_bodies<shape::clump, Rotation, KeepPreviousLoads>;
};

}  // namespace pebble::state
