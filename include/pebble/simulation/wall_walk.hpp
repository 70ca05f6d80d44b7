#pragma once
// The walk of a share's wall contacts, the one place their contact frames are built: for each
// candidate of a wall, the nearest point of its surface (or a mesh's contacts, matched to the
// candidate's history slots by their normals), and for a touching one the frame from the
// element's body and the wall surface's motion there. What is done with a touching contact is
// the caller's (the contact pass's loads, the visitors of touching contacts).
#include <pebble/core/index_range.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/detail/contact_kernel.hpp>
#include <pebble/observe/energy_ledger.hpp>
#include <pebble/rolling/geometry.hpp>
#include <pebble/simulation/contact_levers.hpp>
#include <pebble/simulation/pair_frame.hpp>
#include <pebble/simulation/rolling_shares.hpp>
#include <pebble/simulation/work_split.hpp>
#include <pebble/state/sphere_bodies.hpp>
#include <pebble/wall/mesh.hpp>
#include <pebble/wall/mesh_contact_rule.hpp>
#include <pebble/wall/motion.hpp>
#include <pebble/wall/surface_point.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace pebble::detail {

/// Where a wall contact acts: the arm from the body's centre to the contact point, the point,
/// and the wall's velocity there.
struct wall_point {
  vec3 arm, point, wall_velocity;
};

/// SingleElement and SeparateDrift as for contact_pass; History: a contact's history (a mesh
/// contact met for the first time starts from a fresh one).
template <class Rolling, bool SingleElement, bool SeparateDrift, class History>
class wall_walk {
 public:
  /// Overlaps above overlap_limit times the element's radius are noted in the violation given
  /// to walk.
  explicit wall_walk(double overlap_limit) noexcept : overlap_limit_(overlap_limit) {}

  /// For the candidates [own.first, own.last) of wall w of `set`: apart(history) for a
  /// contact that does not touch, else touching(history, frame, where, body), which may return
  /// the contact's force on the element. A mesh's candidates may have several contacts each
  /// (walk_mesh); with Record a mesh keeps which contact is which.
  template <bool Record, class Bodies, class Set, class Apart, class Touching>
  void walk(const Bodies& bodies, const rolling_shares& shares, Set& set, std::size_t w,
            index_range own, overlap_violation* violation, Apart&& apart,
            Touching&& touching) const noexcept {
    using kind = typename std::remove_const_t<Set>::kind;
    if constexpr (std::is_same_v<kind, wall::mesh>) {
      walk_mesh<Record>(bodies, shares, set, w, own, violation, apart, touching);
    } else {
      const auto& x = bodies.element_positions();
      const auto& r = bodies.element_radii();
      auto& candidates = set.candidates[w];
      auto surface = surface_of(set, w);
      for (std::uint32_t k = own.first; k < own.last; ++k) {
        const std::uint32_t e = candidates.element(k);
        // One nearest-point query gives the distance and the normal (finite walls find both
        // together; asking for each would find the nearest point twice per contact).
        // Aggregate locals not const: core/lanes.hpp, "Locals that are not const".
        wall::surface_point nearest = wall::surface_at(set.walls[w], x[e]);
        const double overlap = r[e] - nearest.distance;
        if (overlap <= 0) {
          apart(candidates.history(k));
          continue;
        }
        touch_wall(bodies, shares, surface, e, -nearest.normal, overlap, violation,
                   candidates.history(k), touching);
      }
    }
  }

 private:
  /// How a wall's surface moves, for all its contacts: the kind's own surface velocity, the
  /// whole-wall motion (none, and no term added, when the wall stands still) and the angular
  /// velocity of both.
  template <class Wall>
  struct surface_motion {
    const Wall& wall;
    const wall::rigid_velocity* carried;
    vec3 spin;

    vec3 velocity_at(const vec3& x) const noexcept {
      return carried ? vec3(wall.velocity_at(x) + carried->at(x)) : wall.velocity_at(x);
    }
  };
  template <class Set>
  static auto surface_of(const Set& set, std::size_t w) noexcept {
    const auto& drive = set.drive[w];
    return surface_motion<typename Set::kind>{
        set.walls[w], drive.moving() ? &drive.velocity() : nullptr, set.angular_velocity(w)};
  }

  /// The one builder of wall contact frames: element e touching the wall whose surface moves as
  /// `surface` with overlap `overlap`, n the unit normal from the element into the wall. Returns
  /// what touching does.
  template <class Bodies, class Wall, class Stored, class Touching>
  decltype(auto) touch_wall(const Bodies& bodies, const rolling_shares& shares,
                            const surface_motion<Wall>& surface, std::uint32_t e, const vec3& n,
                            double overlap, overlap_violation* violation, Stored& history,
                            Touching&& touching) const noexcept {
    const auto& x = bodies.element_positions();
    const auto& r = bodies.element_radii();
    const std::uint32_t b = bodies.body_of(e);
    if (violation) violation->note(b, contact_record::wall, overlap, overlap_limit_ * r[e]);
    vec3 arm = element_arm<SingleElement>(x[e], bodies.position[b], r[e], overlap, n);
    vec3 point = bodies.position[b] + arm;
    vec3 wall_velocity = surface.velocity_at(point);
    const vec3& wall_spin = surface.spin;
    const vec3& wb = bodies.angular_velocity[b];
    contact_frame frame{.normal = n,
                        .overlap = overlap,
                        .relative_velocity = bodies.velocity[b] + wb.cross(arm) - wall_velocity,
                        .drift_velocity = vec3{},
                        .effective_radius = r[e],
                        .effective_mass = bodies.mass(b),
                        .angular_velocity_i = wb,
                        .angular_velocity_j = wall_spin,
                        .drift_angular_velocity_i = vec3{},
                        .drift_angular_velocity_j = wall_spin,
                        .shared_inverse_inertia = 0.0,
                        .arm_length_i = 0.0,
                        .arm_length_j = 0.0};
    if constexpr (rolling::uses_contact_counts<Rolling>) frame.shared_inverse_inertia = shares[b];
    if constexpr (rolling::uses_arm_lengths<Rolling>) frame.arm_length_i = arm.norm();
    if constexpr (SeparateDrift) {
      const state::drift_view drift = drift_of<SeparateDrift>(bodies);
      frame.drift_velocity =
          drift.velocity[b] + drift.angular_velocity[b].cross(arm) - wall_velocity;
      frame.drift_angular_velocity_i = drift.angular_velocity[b];
    }
    return touching(history, frame, wall_point{arm, point, wall_velocity}, b);
  }

  /// The contacts of a mesh's candidates (wall/mesh_contact_rule.hpp), matched to the
  /// candidate's slots by their normals (neighbor/mesh_list.hpp) so that a contact that slides
  /// onto the next triangle keeps its history; with Record the slots learn this evaluation's
  /// contacts and their forces on the wall.
  template <bool Record, class Bodies, class Set, class Apart, class Touching>
  void walk_mesh(const Bodies& bodies, const rolling_shares& shares, Set& set, std::size_t w,
                 index_range own, overlap_violation* violation, Apart&& apart,
                 Touching&& touching) const noexcept {
    using list_type = std::remove_cvref_t<decltype(set.candidates[w])>;
    constexpr std::size_t slots = list_type::slot_count, examined = 16;
    const auto& x = bodies.element_positions();
    const auto& r = bodies.element_radii();
    const wall::mesh& mesh = set.walls[w];
    auto& list = set.candidates[w];
    auto surface = surface_of(set, w);
    for (std::uint32_t k = own.first; k < own.last; ++k) {
      const std::uint32_t e = list.element(k);
      const vec3 local = mesh.to_mesh(x[e]);
      std::array<wall::mesh_touch, slots> touch;
      const std::size_t count = wall::mesh_contacts<examined>(
          *mesh.geometry, local, r[e], list.triangles(k),
          [&](std::uint32_t s) { return list.triangle(s); }, touch);
      std::array<vec3, slots> normal;  // from the wall to the element, world frame
      for (std::size_t i = 0; i < count; ++i) normal[i] = mesh.normal_of(touch[i], local);
      auto& slot = list.slots(k);
      std::array<typename list_type::slot_choice, slots> choice;
      list.match(k, normal, count, choice, [&](std::size_t q) {
        apart(slot[q].history);
        if constexpr (Record) slot[q].active = false;
      });
      for (std::size_t i = 0; i < count; ++i) {
        const double overlap = r[e] - std::sqrt(touch[i].distance2);
        auto& s = slot[choice[i].slot];
        if constexpr (Record) {
          if (choice[i].fresh) apart(s.history);  // a new contact starts from no history
          s.force = -touch_wall(bodies, shares, surface, e, -normal[i], overlap, violation,
                                s.history, touching);
          s.normal = normal[i];
          s.triangle = touch[i].triangle;
          s.active = true;
        } else if (!choice[i].fresh) {
          touch_wall(bodies, shares, surface, e, -normal[i], overlap, violation, s.history,
                     touching);
        } else {
          History fresh{};
          touch_wall(bodies, shares, surface, e, -normal[i], overlap, violation, fresh, touching);
        }
      }
    }
  }

  double overlap_limit_;
};

}  // namespace pebble::detail
