#pragma once
// The vector path of the element-element contacts: the contact law and rolling model evaluated
// on a batch of contacts at once, one per lane (core/lanes.hpp).
//
// The candidates of the rows are tested one by one (a distance and a comparison); the touching
// ones are compacted into a buffer of lanes, stored component by component: which contact, its
// centre offset and radii. A full buffer, or one whose next contact has other pair constants, is
// evaluated as a batch: the bodies' motion and the histories of its contacts are gathered into
// lanes, then its frames are built (pair_frame.hpp: the scalar walk's operations) and the laws
// run on the gathered histories. The loads are then added lane by lane
// in the order of the candidates, each lane's history written back on the way, with each row's
// loads on its own body summed before they are added, as the scalar walk adds them: no two lanes
// write at once, so there are no conflicts, and each body's loads receive the same terms in the
// same order as in the scalar path. Where the lanes compute the scalar operations exactly (no fused
// multiply-adds that the scalar code lacks), the two paths agree to the bit.
#include <pebble/core/contact_history.hpp>
#include <pebble/core/index_range.hpp>
#include <pebble/core/inline.hpp>
#include <pebble/core/lanes.hpp>
#include <pebble/core/pair_table.hpp>
#include <pebble/detail/contact_kernel.hpp>
#include <pebble/simulation/pair_frame.hpp>
#include <pebble/simulation/rolling_shares.hpp>
#include <pebble/simulation/work_split.hpp>
#include <pebble/state/sphere_bodies.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#if PEBBLE_HAS_LANES

namespace pebble::detail {

template <class Contact, class Rolling, bool SingleElement, bool SeparateDrift>
class pair_lanes {
 public:
  using batch = lane::batch;
  static constexpr std::size_t width = batch::size;
  using history_type = contact_history<Contact, Rolling>;
  using pair_entry = pair_constants<Contact, Rolling>;

  /// The pair contacts of the rows `rows` with their loads added to `out`, as
  /// contact_pass::evaluate_pairs does in the scalar path; note(body_i, body_j, overlap,
  /// smaller radius) sees each contact whose overlap exceeds overlap_limit times the smaller
  /// radius. Returns the touching contacts.
  template <bool Commit, class Bodies, class PairList, class Note>
  static std::uint64_t evaluate(const Contact& law, const Rolling& model, index_range rows,
                                const load_target& out, load_step step, const Bodies& bodies,
                                const rolling_shares& shares, PairList& pair_list,
                                const pair_table<Contact, Rolling>& pairs, double overlap_limit,
                                Note&& note) noexcept {
    const auto& x = bodies.element_positions();
    const auto& r = bodies.element_radii();
    const sources<Bodies, PairList> from{bodies, drift_of<SeparateDrift>(bodies), shares,
                                         pair_list};
    buffer lanes{};
    lanes.row_force = vec3::Zero();
    lanes.row_torque = vec3::Zero();
    std::uint64_t touching = 0;
    for (std::uint32_t ei = rows.first; ei < rows.last; ++ei) {
      const std::uint32_t begin = pair_list.row_begin(ei), end = pair_list.row_end(ei);
      if (begin == end) continue;
      const std::uint32_t bi = bodies.body_of(ei);
      // Aggregate locals not const: core/lanes.hpp, "Locals that are not const".
      vec3 xi = x[ei];
      const double ri = r[ei];
      const std::uint32_t material_i = bodies.material[bi];
      // A row of another material starts a batch of other constants at its first contact.
      if (material_i != lanes.material_i) lanes.material_j = no_material;
      lanes.material_i = material_i;
      for (std::uint32_t slot = begin; slot < end; ++slot) {
        const std::uint32_t ej = pair_list.neighbor(slot);
        element_gap gap = gap_between(xi, ri, x[ej], r[ej]);
        if (!gap.touching) {
          if constexpr (Commit) pair_list.history(slot) = history_type{};
          continue;
        }
        const std::uint32_t bj = bodies.body_of(ej);
        const std::uint32_t material_j = bodies.material[bj];
        if (material_j != lanes.material_j) [[unlikely]] {
          if (lanes.count > 0)
            flush_part<Commit>(law, model, lanes, from, out, step, overlap_limit, note);
          lanes.material_j = material_j;
          lanes.constants = &pairs(material_i, material_j);
        }
        lanes.put(lanes.count, {ei, bi, bj, slot}, gap, ri, r[ej]);
        ++touching;
        if (++lanes.count == width)
          flush<Commit>(law, model, lanes, from, out, step, overlap_limit, note);
      }
    }
    if (lanes.count > 0)
      flush_part<Commit>(law, model, lanes, from, out, step, overlap_limit, note);
    lanes.close_row(out);
    return touching;
  }

 private:
  using lane_history = contact_history<Contact, Rolling, batch>;
  using vector = vec3_of<batch>;
  using levers = pair_levers<batch, SingleElement>;
  static constexpr bool has_history = !std::is_empty_v<history_type>;
  static constexpr std::size_t history_doubles =
      has_history ? sizeof(history_type) / sizeof(double) : 1;
  static_assert(!has_history || sizeof(lane_history) == width * sizeof(history_type),
                "a history in lanes must hold, member for member, a batch where the scalar "
                "history holds a double");

  static constexpr std::uint32_t no_material = UINT32_MAX;

  /// Which contact a lane holds.
  struct lane_contact {
    std::uint32_t row, body_i, body_j, slot;
  };

  /// Components of a vector, one contact per lane.
  struct lane_components {
    alignas(64) double c[3][width];

    void put(std::size_t l, const vec3& v) noexcept {
      c[0][l] = v.x();
      c[1][l] = v.y();
      c[2][l] = v.z();
    }
    vector load() const noexcept {
      return {{batch::load_aligned(c[0]), batch::load_aligned(c[1]), batch::load_aligned(c[2])}};
    }
    void store(const vector& v) noexcept {
      for (int a = 0; a < 3; ++a) v.c[a].store_aligned(c[a]);
    }
    vec3 at(std::size_t l) const noexcept { return {c[0][l], c[1][l], c[2][l]}; }
  };
  struct lane_values {
    alignas(64) double v[width];

    batch load() const noexcept { return batch::load_aligned(v); }
  };

  /// Where the buffered contacts' motion and histories are read from.
  template <class Bodies, class PairList>
  struct sources {
    const Bodies& bodies;
    state::drift_view drift;  ///< with SeparateDrift only
    const rolling_shares& shares;
    PairList& pair_list;
  };

  /// The touching contacts waiting for evaluation, and the row whose loads on its own body are
  /// being summed.
  struct buffer {
    std::size_t count = 0;
    const pair_entry* constants = nullptr;
    std::uint32_t material_i = no_material, material_j = no_material;  ///< of constants
    lane_contact which[width];
    lane_components offset, element_i, centre_i, centre_j, velocity_i, spin_i, velocity_j, spin_j,
        drift_velocity_i, drift_spin_i, drift_velocity_j, drift_spin_j;
    lane_values distance2, radius_i, radius_j, mass_sum, share_i, share_j;
    /// Member m of a scalar history is double m of its bytes and batch m of the lanes'.
    alignas(64) double history[history_doubles][width];
    std::uint32_t row = UINT32_MAX, row_body = 0;
    vec3 row_force, row_torque;

    /// Lane l: which contact, and what the walk's distance test found.
    void put(std::size_t l, lane_contact c, const element_gap& gap, double ri, double rj) noexcept {
      which[l] = c;
      offset.put(l, gap.offset);
      distance2.v[l] = gap.distance2;
      radius_i.v[l] = ri;
      radius_j.v[l] = rj;
    }

    /// The lanes' bodies' motion and masses and their stored histories, read once the buffer
    /// is evaluated: kept out of the walk, whose registers then hold the candidate loop's state
    /// only (the walk spilled its registers around each contact when it read these itself).
    template <class Bodies, class PairList>
    void gather(const sources<Bodies, PairList>& from) noexcept {
      const Bodies& bodies = from.bodies;
      for (std::size_t l = 0; l < count; ++l) {
        const std::uint32_t bi = which[l].body_i, bj = which[l].body_j;
        mass_sum.v[l] = bodies.inverse_mass[bi] + bodies.inverse_mass[bj];
        velocity_i.put(l, bodies.velocity[bi]);
        spin_i.put(l, bodies.angular_velocity[bi]);
        velocity_j.put(l, bodies.velocity[bj]);
        spin_j.put(l, bodies.angular_velocity[bj]);
        if constexpr (!SingleElement) {
          element_i.put(l, bodies.element_positions()[which[l].row]);
          centre_i.put(l, bodies.position[bi]);
          centre_j.put(l, bodies.position[bj]);
        }
        if constexpr (SeparateDrift) {
          drift_velocity_i.put(l, from.drift.velocity[bi]);
          drift_spin_i.put(l, from.drift.angular_velocity[bi]);
          drift_velocity_j.put(l, from.drift.velocity[bj]);
          drift_spin_j.put(l, from.drift.angular_velocity[bj]);
        }
        if constexpr (rolling::uses_contact_counts<Rolling>) {
          share_i.v[l] = from.shares[bi];
          share_j.v[l] = from.shares[bj];
        }
        if constexpr (has_history) {
          const auto* bytes =
              reinterpret_cast<const unsigned char*>(&from.pair_list.history(which[l].slot));
          for (std::size_t m = 0; m < history_doubles; ++m)
            std::memcpy(&history[m][l], bytes + m * sizeof(double), sizeof(double));
        }
      }
    }

    /// Lane l's history written back to its stored place.
    void write_back(std::size_t l, history_type& stored) const noexcept {
      if constexpr (has_history) {
        auto* bytes = reinterpret_cast<unsigned char*>(&stored);
        for (std::size_t m = 0; m < history_doubles; ++m)
          std::memcpy(bytes + m * sizeof(double), &history[m][l], sizeof(double));
      }
    }

    /// Lanes past `count` repeat the first contact, so that every lane computes finite values;
    /// they are not written back.
    void pad() noexcept {
      for (std::size_t l = count; l < width; ++l) {
        for (lane_components* v :
             {&offset, &element_i, &centre_i, &centre_j, &velocity_i, &spin_i, &velocity_j, &spin_j,
              &drift_velocity_i, &drift_spin_i, &drift_velocity_j, &drift_spin_j})
          for (int a = 0; a < 3; ++a) v->c[a][l] = v->c[a][0];
        for (lane_values* v : {&distance2, &radius_i, &radius_j, &mass_sum, &share_i, &share_j})
          v->v[l] = v->v[0];
        for (auto& member : history) member[l] = member[0];
      }
    }

    /// Adds the summed loads of the current row to its body, as the scalar walk does at a row's
    /// end.
    void close_row(const load_target& out) noexcept {
      if (row == UINT32_MAX) return;
      out.force[row_body] += row_force;
      out.torque[row_body] += row_torque;
      row_force = vec3::Zero();
      row_torque = vec3::Zero();
    }
  };

  /// Evaluates the buffered contacts as one batch, adds their loads and empties the buffer.
  template <bool Commit, class Bodies, class PairList, class Note>
  static void flush(const Contact& law, const Rolling& model, buffer& b,
                    const sources<Bodies, PairList>& from, const load_target& out, load_step step,
                    double overlap_limit, Note& note) noexcept {
    b.gather(from);
    b.pad();
    // Aggregate locals not const: core/lanes.hpp, "Locals that are not const".
    vector offset = b.offset.load(), element_i = b.element_i.load(), centre_i = b.centre_i.load(),
           centre_j = b.centre_j.load(), velocity_i = b.velocity_i.load(), spin_i = b.spin_i.load(),
           velocity_j = b.velocity_j.load(), spin_j = b.spin_j.load(),
           drift_velocity_i = b.drift_velocity_i.load(), drift_spin_i = b.drift_spin_i.load(),
           drift_velocity_j = b.drift_velocity_j.load(), drift_spin_j = b.drift_spin_j.load();
    batch distance2 = b.distance2.load(), radius_i = b.radius_i.load(),
          radius_j = b.radius_j.load(), mass_sum = b.mass_sum.load(), share_i = b.share_i.load(),
          share_j = b.share_j.load();
    pair_normal<batch> g = normal_of_pair(offset, distance2, radius_i, radius_j, mass_sum);
    levers lever =
        levers_of_pair<SingleElement>(g, radius_i, radius_j, element_i, centre_i, centre_j);
    basic_contact_frame<batch> frame = frame_of_pair<Rolling, SeparateDrift>(
        g, lever, velocity_i, spin_i, velocity_j, spin_j, drift_velocity_i, drift_spin_i,
        drift_velocity_j, drift_spin_j, share_i, share_j);
    lane_history history{};
    if constexpr (has_history)
      std::memcpy(static_cast<void*>(&history), b.history, sizeof(lane_history));
    basic_contact_loads<batch> loads =
        resolve_contact<SeparateDrift>(law, model, frame, *b.constants, history, step);
    if constexpr (Commit && has_history)
      std::memcpy(b.history, static_cast<const void*>(&history), sizeof(lane_history));
    batch smaller = lane::min(radius_i, radius_j);
    if (lane::any(frame.overlap > overlap_limit * smaller))
      note_deep(b, frame.overlap, smaller, note);

    auto [torque_on_i, taken_from_j] = lever.torques(loads.force_on_i);
    if constexpr (Rolling::active) taken_from_j -= loads.rolling.on_j;
    lane_components force, torque_i, rolling_i, torque_j;
    force.store(loads.force_on_i);
    torque_i.store(torque_on_i);
    if constexpr (Rolling::active) rolling_i.store(loads.rolling.on_i);
    torque_j.store(taken_from_j);
    for (std::size_t l = 0; l < b.count; ++l) {
      const lane_contact& c = b.which[l];
      if constexpr (Commit) b.write_back(l, from.pair_list.history(c.slot));
      if (c.row != b.row) {
        b.close_row(out);
        b.row = c.row;
        b.row_body = c.body_i;
      }
      vec3 f = force.at(l);
      b.row_force += f;
      b.row_torque += torque_i.at(l);
      if constexpr (Rolling::active) b.row_torque += rolling_i.at(l);
      out.subtract(c.body_j, f, torque_j.at(l));
    }
    b.count = 0;
  }

  /// flush() for a buffer that is not full (at a change of the pair constants and at the end):
  /// kept out of line, so that the walk's registers serve the one flush of full buffers.
  template <bool Commit, class Bodies, class PairList, class Note>
  [[gnu::noinline, gnu::cold]] PEBBLE_HOT static void flush_part(
      const Contact& law, const Rolling& model, buffer& b, const sources<Bodies, PairList>& from,
      const load_target& out, load_step step, double overlap_limit, Note& note) noexcept {
    flush<Commit>(law, model, b, from, out, step, overlap_limit, note);
  }

  /// Hands the lanes' overlaps and smaller radii to note, for the rare batch that has a contact
  /// deeper than the limit.
  template <class Note>
  static void note_deep(const buffer& b, const batch& overlap, const batch& smaller,
                        Note& note) noexcept {
    lane_values depth, radius;
    overlap.store_aligned(depth.v);
    smaller.store_aligned(radius.v);
    for (std::size_t l = 0; l < b.count; ++l)
      note(b.which[l].body_i, b.which[l].body_j, depth.v[l], radius.v[l]);
  }
};

}  // namespace pebble::detail

#endif
