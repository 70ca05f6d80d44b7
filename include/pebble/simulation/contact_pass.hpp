#pragma once
// The contact pass of a load evaluation: every element-element and element-wall contact of a
// thread's share, through the contact law and rolling model it holds, and the visitor of the
// touching contacts that observers use. Both walk the contacts the same two ways (walk_pairs
// here, and wall_walk.hpp), the places the scalar contact frames are built; with VectorContacts
// the pair contacts of a step go to the lane kernel (pair_lanes.hpp). Both pair walks build
// their frames with pair_frame.hpp (the tests hold the two to the bit). The bodies, lists,
// walls, pair constants, rolling shares, ledger and the share's load target are given to it.
#include <pebble/core/contact_history.hpp>
#include <pebble/core/index_range.hpp>
#include <pebble/core/inline.hpp>
#include <pebble/core/pair_table.hpp>
#include <pebble/detail/contact_kernel.hpp>
#include <pebble/detail/wall_load.hpp>
#include <pebble/observe/energy_ledger.hpp>
#include <pebble/rolling/geometry.hpp>
#include <pebble/simulation/pair_frame.hpp>
#include <pebble/simulation/pair_lanes.hpp>
#include <pebble/simulation/rolling_shares.hpp>
#include <pebble/simulation/wall_walk.hpp>
#include <pebble/simulation/work_split.hpp>
#include <pebble/state/sphere_bodies.hpp>

#include <algorithm>
#include <cstdint>

namespace pebble::detail {

/// SingleElement: every body is one sphere (its element centre is its centre). SeparateDrift:
/// the bodies keep the velocities of the last drift apart from those of the evaluation.
/// VectorContacts: the element-element contacts of a step are evaluated in lanes
/// (pair_lanes.hpp); the walls, the ledger's records and the visitors stay scalar.
template <class Contact, class Rolling, bool SingleElement, bool SeparateDrift,
          bool VectorContacts = false>
class contact_pass {
 public:
  using history_type = contact_history<Contact, Rolling>;
  using pair_table_type = pair_table<Contact, Rolling>;
  using pair_entry = typename pair_table_type::entry;

  contact_pass(const Contact& contact, const Rolling& rolling)
      : contact_(contact), rolling_(rolling) {}

  const Contact& contact_law() const noexcept { return contact_; }
  const Rolling& rolling_model() const noexcept { return rolling_; }

  /// Writes or reads the laws' parameters and the overlap limit (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(contact_, rolling_, overlap_limit_);
  }

  /// Overlaps above this fraction of the smaller radius are reported (validated by the caller).
  void overlap_limit(double fraction) noexcept { overlap_limit_ = fraction; }
  double overlap_limit() const noexcept { return overlap_limit_; }

  /// Share `lane`'s part of the pass: it zeroes the loads of its bodies, then adds the loads of
  /// the neighbour-list rows and wall candidates of its elements; loads on later shares'
  /// bodies go to its spills. With Commit the histories advance by step.history_step; without,
  /// they are read and left as they are. Returns the work done: the candidates visited plus
  /// work_share::touching_work per touching contact.
  template <bool Commit, class Bodies, class PairList, class Walls, class Share, class Ledger>
  double evaluate_share(Share& share, unsigned lane, load_step step, Bodies& bodies,
                        PairList& pair_list, Walls& walls, const pair_table_type& pairs,
                        const rolling_shares& shares, Ledger& ledger) const {
    state::zero_loads(bodies.force.data(), bodies.torque.data(), share.bodies);
    const load_target out{bodies.force.data(), bodies.torque.data(), share.bodies.last,
                          &share.spills};
    const index_range rows{
        share.elements.first,
        std::min(share.elements.last, static_cast<std::uint32_t>(pair_list.rows()))};
    std::uint64_t candidates = 0, touching = 0;
    if (rows.first < rows.last)
      candidates += pair_list.row_begin(rows.last) - pair_list.row_begin(rows.first);
    touching += evaluate_pairs<Commit>(rows, out, share.pair_violation, lane, step, bodies, shares,
                                       pair_list, pairs, ledger);
    walls.for_each_set([&](auto& set) {
      candidates += evaluate_walls<Commit>(set, share.elements, out, share.wall_violation, lane,
                                           step, bodies, shares, pairs, ledger, touching);
    });
    return static_cast<double>(candidates) + Share::touching_work * static_cast<double>(touching);
  }

  /// Calls f(frame, pair constants, history, contact point, body_i, body_j) for every touching
  /// contact at the current positions and velocities (body_j is contact_record::wall for a
  /// wall), without changing any history.
  template <class Bodies, class PairList, class Walls, class F>
  void visit_touching(const Bodies& bodies, const rolling_shares& shares, const PairList& pair_list,
                      const Walls& walls, const pair_table_type& pairs, F&& f) const {
    const index_range rows{0, static_cast<std::uint32_t>(pair_list.rows())};
    walk_pairs(
        bodies, shares, pair_list, pairs, rows, nullptr, [](std::uint32_t) {},
        [&](std::uint32_t slot, const contact_frame& frame, const levers_type& levers,
            const pair_entry& p, std::uint32_t bi, std::uint32_t bj, vec3&, vec3&) {
          f(frame, p, pair_list.history(slot), bodies.position[bi] + levers.arm_i(), bi, bj);
        },
        [](std::uint32_t, const vec3&, const vec3&) {});
    walls.for_each_set([&](const auto& set) {
      for (std::size_t w = 0; w < set.walls.size(); ++w) {
        walls_walk().template walk<false>(
            bodies, shares, set, w, {0, static_cast<std::uint32_t>(set.candidates[w].size())},
            nullptr, [](const history_type&) {},
            [&](const history_type& history, const contact_frame& frame, const wall_point& where,
                std::uint32_t b) {
              f(frame, pairs(bodies.material[b], set.material[w]), history, where.point, b,
                contact_record::wall);
            });
      }
    });
  }

  /// The loads of a touching contact at the current state, its history left as it is.
  contact_loads loads_at(const contact_frame& frame, const pair_entry& p,
                         const history_type& history, double time_step) const noexcept {
    history_type copy = history;
    return resolve<false>(frame, p, copy, {time_step, 0.0});
  }

 private:
  using levers_type = pair_levers<double, SingleElement>;
  using wall_walk_type = wall_walk<Rolling, SingleElement, SeparateDrift, history_type>;

  wall_walk_type walls_walk() const noexcept { return wall_walk_type{overlap_limit_}; }

  /// The one builder of pair contact frames. For the candidate pairs of the rows `rows`:
  /// apart(slot) when the two elements do not touch; else touching(slot, frame, levers,
  /// constants, body_i, body_j) with the contact's frame and lever arms (contact_levers.hpp);
  /// row_done(body_i) after each row that has candidates. Element i's state is read once per
  /// row into locals: the compiler then keeps it in registers across the row, which it does not
  /// for the same values gathered in a struct (measured: 2 % more instructions per step).
  template <class Bodies, class PairList, class Apart, class Touching, class RowDone>
  void walk_pairs(const Bodies& bodies, const rolling_shares& shares, PairList& pair_list,
                  const pair_table_type& pairs, index_range rows, overlap_violation* violation,
                  Apart&& apart, Touching&& touching, RowDone&& row_done) const noexcept {
    const auto& x = bodies.element_positions();
    const auto& r = bodies.element_radii();
    [[maybe_unused]] const state::drift_view drift = drift_of<SeparateDrift>(bodies);
    for (std::uint32_t ei = rows.first; ei < rows.last; ++ei) {
      const std::uint32_t begin = pair_list.row_begin(ei), end = pair_list.row_end(ei);
      if (begin == end) continue;
      const std::uint32_t bi = bodies.body_of(ei);
      // Aggregate locals not const: core/lanes.hpp, "Locals that are not const".
      vec3 xi = x[ei], centre_i = bodies.position[bi];
      vec3 vi = bodies.velocity[bi], wi = bodies.angular_velocity[bi];
      vec3 drift_vi = vec3::Zero(), drift_wi = vec3::Zero();  // read with SeparateDrift only
      if constexpr (SeparateDrift) {
        drift_vi = drift.velocity[bi];
        drift_wi = drift.angular_velocity[bi];
      }
      const double ri = r[ei], inv_mi = bodies.inverse_mass[bi];
      [[maybe_unused]] const double share_i = rolling_share(shares, bi);
      const pair_entry* pairs_of_i = pairs.row(bodies.material[bi]);
      vec3 force_i = vec3::Zero(), torque_i = vec3::Zero();
      for (std::uint32_t slot = begin; slot < end; ++slot) {
        const std::uint32_t ej = pair_list.neighbor(slot);
        const double rj = r[ej];
        const element_gap gap = gap_between(xi, ri, x[ej], rj);
        if (!gap.touching) {
          apart(slot);
          continue;
        }
        const std::uint32_t bj = bodies.body_of(ej);
        // The frame of pair_frame.hpp, as the lane kernel builds it (its locals not const).
        pair_normal<double> g =
            normal_of_pair(gap.offset, gap.distance2, ri, rj, inv_mi + bodies.inverse_mass[bj]);
        if (violation) note_overlap(*violation, bi, bj, g.overlap, std::min(ri, rj));
        levers_type levers =
            levers_of_pair<SingleElement>(g, ri, rj, xi, centre_i, bodies.position[bj]);
        vec3 drift_vj = vec3::Zero(), drift_wj = vec3::Zero();
        if constexpr (SeparateDrift) {
          drift_vj = drift.velocity[bj];
          drift_wj = drift.angular_velocity[bj];
        }
        contact_frame frame = frame_of_pair<Rolling, SeparateDrift>(
            g, levers, vi, wi, bodies.velocity[bj], bodies.angular_velocity[bj], drift_vi, drift_wi,
            drift_vj, drift_wj, share_i, rolling_share(shares, bj));
        touching(slot, frame, levers, pairs_of_i[bodies.material[bj]], bi, bj, force_i, torque_i);
      }
      row_done(bi, force_i, torque_i);
    }
  }

  /// Body b's rolling share, read only for rolling models that use it.
  static double rolling_share(const rolling_shares& shares, std::uint32_t b) noexcept {
    if constexpr (rolling::uses_contact_counts<Rolling>)
      return shares[b];
    else
      return 0;
  }

  void note_overlap(overlap_violation& v, std::uint32_t i, std::uint32_t j, double overlap,
                    double smaller_radius) const noexcept {
    v.note(i, j, overlap, overlap_limit_ * smaller_radius);
  }

  template <bool Commit, class Bodies, class PairList, class Ledger>
  PEBBLE_HOT std::uint64_t evaluate_pairs(index_range rows, load_target out,
                                          overlap_violation& violation,
                                          [[maybe_unused]] unsigned lane, load_step step,
                                          const Bodies& bodies, const rolling_shares& shares,
                                          PairList& pair_list, const pair_table_type& pairs,
                                          Ledger& ledger) const {
#if PEBBLE_HAS_LANES
    if constexpr (VectorContacts && !Ledger::enabled)
      return pair_lanes<Contact, Rolling, SingleElement, SeparateDrift>::template evaluate<Commit>(
          contact_, rolling_, rows, out, step, bodies, shares, pair_list, pairs, overlap_limit_,
          [&](std::uint32_t bi, std::uint32_t bj, double overlap, double smaller_radius) {
            note_overlap(violation, bi, bj, overlap, smaller_radius);
          });
#endif
    std::uint64_t touching = 0;  // a local: kept in a register through the loop
    walk_pairs(
        bodies, shares, pair_list, pairs, rows, &violation,
        [&](std::uint32_t slot) {
          if constexpr (Commit) pair_list.history(slot) = history_type{};
        },
        [&](std::uint32_t slot, const contact_frame& frame, const levers_type& levers,
            const pair_entry& p, std::uint32_t bi, std::uint32_t bj, vec3& force_i,
            vec3& torque_i) {
          contact_loads loads = resolve<Commit>(frame, p, pair_list.history(slot), step);
          ++touching;
          force_i += loads.force_on_i;
          auto [torque_on_i, taken_from_j] = levers.torques(loads.force_on_i);  // j loses it
          torque_i += torque_on_i;
          if constexpr (Rolling::active) {
            torque_i += loads.rolling.on_i;
            taken_from_j -= loads.rolling.on_j;
          }
          out.subtract(bj, loads.force_on_i, taken_from_j);
          if constexpr (Ledger::enabled)
            ledger.record(lane, {bi, bj, bodies.position[bi] + levers.arm_i(), frame.normal,
                                 vec3::Zero(), loads.law.normal, loads.law.normal_elastic,
                                 loads.law.tangential, loads.rolling.on_i, loads.rolling.on_j});
        },
        [&](std::uint32_t bi, const vec3& force_i, const vec3& torque_i) {
          out.force[bi] += force_i;
          out.torque[bi] += torque_i;
        });
    return touching;
  }

  /// Returns the number of candidates visited.
  template <bool Commit, class Set, class Bodies, class Ledger>
  PEBBLE_HOT std::uint64_t evaluate_walls(Set& set, index_range elements, const load_target& out,
                                          overlap_violation& violation,
                                          [[maybe_unused]] unsigned lane, load_step step,
                                          const Bodies& bodies, const rolling_shares& shares,
                                          const pair_table_type& pairs, Ledger& ledger,
                                          std::uint64_t& touching) const {
    std::uint64_t candidates = 0;
    for (std::size_t w = 0; w < set.walls.size(); ++w) {
      wall_load on_wall;
      const index_range within = set.candidates[w].within(elements);
      candidates += within.last - within.first;
      walls_walk().template walk<Commit>(
          bodies, shares, set, w, within, &violation,
          [&](history_type& history) {
            if constexpr (Commit) history = history_type{};
          },
          [&](history_type& history, const contact_frame& frame, const wall_point& where,
              std::uint32_t b) {
            const pair_entry& p = pairs(bodies.material[b], set.material[w]);
            contact_loads loads = resolve<Commit>(frame, p, history, step);
            ++touching;
            out.force[b] += loads.force_on_i;
            out.torque[b] += where.arm.cross(loads.force_on_i);
            if constexpr (Rolling::active) out.torque[b] += loads.rolling.on_i;
            on_wall.force -= loads.force_on_i;
            on_wall.torque -= where.point.cross(loads.force_on_i);
            if constexpr (Ledger::enabled)
              ledger.record(lane, {b, contact_record::wall, where.point, frame.normal,
                                   where.wall_velocity, loads.law.normal, loads.law.normal_elastic,
                                   loads.law.tangential, loads.rolling.on_i, loads.rolling.on_j});
            return loads.force_on_i;
          });
      set.thread_load[lane * set.walls.size() + w] = on_wall;
    }
    return candidates;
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
