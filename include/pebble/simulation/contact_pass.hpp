#pragma once
// The contact pass of a load evaluation: every element-element and element-wall contact of a
// thread's share, through the contact law and rolling model it holds, and the visitor of the
// touching contacts that observers use. Both build their contact frames with the same two
// functions (pair_frame, wall_frame), so the geometry and kinematics of a contact are written
// once. The bodies, lists, walls, pair constants, ledger and the share's load target are given
// to it.
#include <pebble/core/index_range.hpp>
#include <pebble/core/inline.hpp>
#include <pebble/core/pair_table.hpp>
#include <pebble/core/contact_history.hpp>
#include <pebble/detail/contact_kernel.hpp>
#include <pebble/observe/energy_ledger.hpp>
#include <pebble/simulation/contact_levers.hpp>
#include <pebble/simulation/work_split.hpp>
#include <pebble/state/sphere_bodies.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pebble::detail {

/// SingleElement: every body is one sphere (its element centre is its centre). SeparateDrift:
/// the bodies keep the velocities of the last drift apart from those of the evaluation.
template <class Contact, class Rolling, bool SingleElement, bool SeparateDrift>
class contact_pass {
 public:
  using history_type = contact_history<Contact, Rolling>;
  using pair_table_type = pair_table<Contact, Rolling>;
  using pair_entry = typename pair_table_type::entry;

  contact_pass(const Contact& contact, const Rolling& rolling)
      : contact_(contact), rolling_(rolling) {}

  const Contact& contact_law() const noexcept { return contact_; }
  const Rolling& rolling_model() const noexcept { return rolling_; }

  /// Overlaps above this fraction of the smaller radius are reported (validated by the caller).
  void overlap_limit(double fraction) noexcept { overlap_limit_ = fraction; }

  /// Thread `lane`'s part of the pass: it zeroes the loads of its bodies, then adds the loads of
  /// the neighbour-list rows and wall candidates of its elements; loads on later threads'
  /// bodies go to its spills. With Commit the histories advance by step.history_step; without,
  /// they are read and left as they are.
  template <bool Commit, class Bodies, class PairList, class Walls, class Share, class Ledger>
  void evaluate_share(Share& share, unsigned lane, load_step step, Bodies& bodies,
                      PairList& pair_list, Walls& walls, const pair_table_type& pairs,
                      Ledger& ledger) const {
    state::zero_loads(bodies.force.data(), bodies.torque.data(), share.bodies);
    const load_target out{bodies.force.data(), bodies.torque.data(), share.bodies.last,
                          &share.spills};
    const index_range rows{
        share.elements.first,
        std::min(share.elements.last, static_cast<std::uint32_t>(pair_list.rows()))};
    evaluate_pairs<Commit>(rows, out, share.pair_violation, lane, step, bodies, pair_list, pairs,
                           ledger);
    walls.for_each_set([&](auto& set) {
      evaluate_walls<Commit>(set, share.elements, out, share.wall_violation, lane, step, bodies,
                             pairs, ledger);
    });
  }

  /// Calls f(frame, pair constants, history, body_i, body_j) for every touching contact at the
  /// current positions and velocities (body_j is contact_record::wall for a wall), without
  /// changing any history.
  template <class Bodies, class PairList, class Walls, class F>
  void visit_touching(const Bodies& bodies, const PairList& pair_list, const Walls& walls,
                      const pair_table_type& pairs, F&& f) const {
    const auto& x = bodies.element_positions();
    const auto& r = bodies.element_radii();
    const state::drift_motion* drift = drift_of(bodies);
    for (std::uint32_t ei = 0; ei < pair_list.rows(); ++ei) {
      const element_side i = side_of(bodies, drift, ei, pairs);
      for (std::uint32_t slot = pair_list.row_begin(ei); slot < pair_list.row_end(ei); ++slot) {
        const std::uint32_t ej = pair_list.neighbor(slot);
        const vec3 d = x[ej] - i.position;
        const double reach = i.radius + r[ej], distance2 = d.squaredNorm();
        if (distance2 >= reach * reach) continue;
        const auto c = pair_frame(bodies, drift, i, ej, d, distance2, reach);
        f(c.frame, i.pairs[bodies.material[c.body_j]], pair_list.history(slot), i.body, c.body_j);
      }
    }
    walls.for_each_set([&](const auto& set) {
      for (std::size_t w = 0; w < set.walls.size(); ++w) {
        const auto& wall = set.walls[w];
        for (std::size_t k = 0; k < set.candidates[w].size(); ++k) {
          const std::uint32_t e = set.candidates[w].element(k);
          const double overlap = r[e] - wall.signed_distance(x[e]);
          if (overlap <= 0) continue;
          const wall_contact c =
              wall_frame(bodies, drift, wall, wall.angular_velocity(), e, overlap);
          f(c.frame, pairs(bodies.material[c.body], set.material[w]), set.candidates[w].history(k),
            c.body, contact_record::wall);
        }
      }
    });
  }

 private:
  /// The state of element e and its body that all of e's pair contacts read.
  struct element_side {
    std::uint32_t body;
    vec3 position, centre, velocity, angular_velocity;
    vec3 drift_velocity, drift_angular_velocity;  ///< set with SeparateDrift only
    double radius, inverse_mass, inverse_inertia;
    const pair_entry* pairs;  ///< the pair constants of the body's material against each other
  };

  /// A touching pair: its frame, its lever arms (contact_levers.hpp) and j's body.
  template <class Levers>
  struct pair_contact {
    contact_frame frame;
    Levers levers;
    std::uint32_t body_j;
  };

  /// A touching element-wall contact: its frame, the arm from the body's centre to the contact
  /// point, the point and the wall's velocity there.
  struct wall_contact {
    contact_frame frame;
    vec3 arm, point, wall_velocity;
    std::uint32_t body;
  };

  template <class Bodies>
  static const state::drift_motion* drift_of([[maybe_unused]] const Bodies& bodies) noexcept {
    if constexpr (SeparateDrift)
      return bodies.drift_motions();
    else
      return nullptr;
  }

  template <class Bodies>
  static element_side side_of(const Bodies& bodies,
                              [[maybe_unused]] const state::drift_motion* drift, std::uint32_t e,
                              const pair_table_type& pairs) noexcept {
    const std::uint32_t b = bodies.body_of(e);
    element_side side{b,
                      bodies.element_positions()[e],
                      bodies.position[b],
                      bodies.velocity[b],
                      bodies.angular_velocity[b],
                      vec3{},
                      vec3{},
                      bodies.element_radii()[e],
                      bodies.inverse_mass[b],
                      bodies.rolling_inverse_inertia(b),
                      pairs.row(bodies.material[b])};
    if constexpr (SeparateDrift) {
      side.drift_velocity = drift[b].velocity;
      side.drift_angular_velocity = drift[b].angular_velocity;
    }
    return side;
  }

  /// Lever arm from a body centre to the contact point x_c = x_e + (r_e - delta/2) n of its
  /// element e. A sphere's element centre is its body centre, so its arm is (r - delta/2) n
  /// exactly; written generally, x_e - X would cost a subtraction that floating point cannot
  /// fold away.
  static vec3 element_arm([[maybe_unused]] const vec3& element, [[maybe_unused]] const vec3& centre,
                          double radius, double overlap, const vec3& n) noexcept {
    if constexpr (SingleElement)
      return (radius - 0.5 * overlap) * n;
    else
      return (element - centre) + (radius - 0.5 * overlap) * n;
  }

  /// The frame of element i's contact with element ej, at separation d (from i to ej) with
  /// |d|^2 = distance2 below reach^2, reach the sum of the radii.
  template <class Bodies>
  static auto pair_frame(const Bodies& bodies, [[maybe_unused]] const state::drift_motion* drift,
                         const element_side& i, std::uint32_t ej, const vec3& d, double distance2,
                         double reach) noexcept {
    const std::uint32_t bj = bodies.body_of(ej);
    const double rj = bodies.element_radii()[ej];
    const double distance = std::sqrt(distance2);
    const double overlap = reach - distance;
    // 1/distance, R* = r_i r_j / reach and m* = 1 / (1/m_i + 1/m_j) from one division.
    const double mass_sum = i.inverse_mass + bodies.inverse_mass[bj];
    const double reciprocal = 1 / (distance * reach * mass_sum);
    const vec3 n = d * (reach * mass_sum * reciprocal);
    const auto levers = [&] {
      if constexpr (SingleElement) {
        return sphere_levers{n, i.radius - 0.5 * overlap, rj - 0.5 * overlap};
      } else {
        const vec3 arm_i = element_arm(i.position, i.centre, i.radius, overlap, n);
        return element_levers{arm_i, (i.centre + arm_i) - bodies.position[bj]};
      }
    }();
    const vec3& wj = bodies.angular_velocity[bj];
    pair_contact<decltype(levers)> c{
        {n, overlap,
         levers.relative_velocity(i.velocity, i.angular_velocity, bodies.velocity[bj], wj), vec3{},
         i.radius * rj * distance * mass_sum * reciprocal, distance * reach * reciprocal,
         i.angular_velocity, wj, vec3{}, vec3{},
         i.inverse_inertia + bodies.rolling_inverse_inertia(bj)},
        levers,
        bj};
    if constexpr (SeparateDrift) {
      const vec3& drift_wj = drift[bj].angular_velocity;
      c.frame.drift_velocity = levers.relative_velocity(i.drift_velocity, i.drift_angular_velocity,
                                                        drift[bj].velocity, drift_wj);
      c.frame.drift_angular_velocity_i = i.drift_angular_velocity;
      c.frame.drift_angular_velocity_j = drift_wj;
    }
    return c;
  }

  /// The frame of element e's contact with `wall` (turning at wall_spin) at `overlap` > 0.
  template <class Bodies, class Wall>
  static wall_contact wall_frame(const Bodies& bodies,
                                 [[maybe_unused]] const state::drift_motion* drift,
                                 const Wall& wall, const vec3& wall_spin, std::uint32_t e,
                                 double overlap) noexcept {
    const vec3& xe = bodies.element_positions()[e];
    const std::uint32_t b = bodies.body_of(e);
    const vec3 n = -wall.normal_at(xe);
    const vec3 arm = element_arm(xe, bodies.position[b], bodies.element_radii()[e], overlap, n);
    const vec3 point = bodies.position[b] + arm;
    const vec3 wall_velocity = wall.velocity_at(point);
    const vec3& wb = bodies.angular_velocity[b];
    wall_contact c{{n, overlap, bodies.velocity[b] + wb.cross(arm) - wall_velocity, vec3{},
                    bodies.element_radii()[e], bodies.mass(b), wb, wall_spin, vec3{}, wall_spin,
                    bodies.rolling_inverse_inertia(b)},
                   arm,
                   point,
                   wall_velocity,
                   b};
    if constexpr (SeparateDrift) {
      c.frame.drift_velocity =
          drift[b].velocity + drift[b].angular_velocity.cross(arm) - wall_velocity;
      c.frame.drift_angular_velocity_i = drift[b].angular_velocity;
    }
    return c;
  }

  void note_overlap(overlap_violation& v, std::uint32_t i, std::uint32_t j, double overlap,
                    double smaller_radius) const noexcept {
    if (v.found || overlap <= overlap_limit_ * smaller_radius) return;
    v = {true, i, j, overlap, overlap_limit_ * smaller_radius};
  }

  template <bool Commit, class Bodies, class PairList, class Ledger>
  PEBBLE_HOT void evaluate_pairs(index_range rows, load_target out, overlap_violation& violation,
                                 [[maybe_unused]] unsigned lane, load_step step,
                                 const Bodies& bodies, PairList& pair_list,
                                 const pair_table_type& pairs, Ledger& ledger) const {
    const auto& x = bodies.element_positions();
    const auto& r = bodies.element_radii();
    const state::drift_motion* drift = drift_of(bodies);
    for (std::uint32_t ei = rows.first; ei < rows.last; ++ei) {
      const std::uint32_t begin = pair_list.row_begin(ei), end = pair_list.row_end(ei);
      if (begin == end) continue;
      const element_side i = side_of(bodies, drift, ei, pairs);
      vec3 force_i = vec3::Zero(), torque_i = vec3::Zero();
      for (std::uint32_t slot = begin; slot < end; ++slot) {
        const std::uint32_t ej = pair_list.neighbor(slot);
        const vec3 d = x[ej] - i.position;
        const double reach = i.radius + r[ej];
        const double distance2 = d.squaredNorm();
        if (distance2 >= reach * reach) {
          if constexpr (Commit) pair_list.history(slot) = history_type{};
          continue;
        }
        const auto c = pair_frame(bodies, drift, i, ej, d, distance2, reach);
        note_overlap(violation, i.body, c.body_j, c.frame.overlap, std::min(i.radius, r[ej]));
        const pair_entry& p = i.pairs[bodies.material[c.body_j]];
        const contact_loads loads = resolve<Commit>(c.frame, p, pair_list.history(slot), step);
        force_i += loads.force_on_i;
        auto [torque_on_i, taken_from_j] = c.levers.torques(loads.force_on_i);  // j loses it
        torque_i += torque_on_i;
        if constexpr (Rolling::active) {
          torque_i += loads.rolling.on_i;
          taken_from_j -= loads.rolling.on_j;
        }
        out.subtract(c.body_j, loads.force_on_i, taken_from_j);
        if constexpr (Ledger::enabled)
          ledger.record(lane, {i.body, c.body_j, i.centre + c.levers.arm_i(), c.frame.normal,
                               vec3::Zero(), loads.law.normal, loads.law.normal_elastic,
                               loads.law.tangential, loads.rolling.on_i, loads.rolling.on_j});
      }
      out.force[i.body] += force_i;
      out.torque[i.body] += torque_i;
    }
  }

  template <bool Commit, class Set, class Bodies, class Ledger>
  PEBBLE_HOT void evaluate_walls(Set& set, index_range elements, const load_target& out,
                                 overlap_violation& violation, unsigned lane, load_step step,
                                 const Bodies& bodies, const pair_table_type& pairs,
                                 Ledger& ledger) const {
    const auto& x = bodies.element_positions();
    const auto& r = bodies.element_radii();
    const state::drift_motion* drift = drift_of(bodies);
    for (std::size_t w = 0; w < set.walls.size(); ++w) {
      const auto& wall = set.walls[w];
      auto& candidates = set.candidates[w];
      const vec3 wall_spin = wall.angular_velocity();
      vec3 wall_force = vec3::Zero();
      const index_range own = candidates.within(elements);
      for (std::uint32_t k = own.first; k < own.last; ++k) {
        const std::uint32_t e = candidates.element(k);
        const double overlap = r[e] - wall.signed_distance(x[e]);
        if (overlap <= 0) {
          if constexpr (Commit) candidates.history(k) = history_type{};
          continue;
        }
        const wall_contact c = wall_frame(bodies, drift, wall, wall_spin, e, overlap);
        note_overlap(violation, c.body, contact_record::wall, overlap, r[e]);
        const pair_entry& p = pairs(bodies.material[c.body], set.material[w]);
        const contact_loads loads = resolve<Commit>(c.frame, p, candidates.history(k), step);
        out.force[c.body] += loads.force_on_i;
        out.torque[c.body] += c.arm.cross(loads.force_on_i);
        if constexpr (Rolling::active) out.torque[c.body] += loads.rolling.on_i;
        wall_force -= loads.force_on_i;
        if constexpr (Ledger::enabled)
          ledger.record(lane, {c.body, contact_record::wall, c.point, c.frame.normal,
                               c.wall_velocity, loads.law.normal, loads.law.normal_elastic,
                               loads.law.tangential, loads.rolling.on_i, loads.rolling.on_j});
      }
      set.thread_force[lane * set.walls.size() + w] = wall_force;
    }
  }

  /// The loads of one contact; with Commit its stored history advances, without it a copy does.
  template <bool Commit>
  contact_loads resolve(const contact_frame& frame, const pair_entry& p, history_type& stored,
                        load_step step) const noexcept {
    if constexpr (Commit) {
      return resolve_contact<SeparateDrift>(contact_, rolling_, frame, p, stored, step);
    } else {
      history_type copy = stored;
      return resolve_contact<SeparateDrift>(contact_, rolling_, frame, p, copy, step);
    }
  }

  Contact contact_;
  Rolling rolling_;
  double overlap_limit_ = 0.5;
};

}  // namespace pebble::detail
