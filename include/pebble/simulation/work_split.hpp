#pragma once
// How a step's work is shared between threads, and the one owner of the rule that no load
// spilled between threads outlives the step that spilled it. Body passes split the bodies
// evenly; the contact pass gives each thread a range of bodies (and the neighbour-list rows and
// wall contacts of their elements) split where the measured contact time is shared evenly.
// Loads on a later thread's bodies are spilled into the thread's list and added by the next
// body pass, or at once when no body pass follows (docs/design.md, "Threads"). It holds the team,
// the shares and their spills; the bodies' load arrays and the neighbour list are given to it.
#include <pebble/core/index_range.hpp>
#include <pebble/core/inline.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/detail/thread_team.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pebble::detail {

/// The deepest overlap above the limit a thread met in a contact pass, if any.
struct overlap_violation {
  bool found = false;
  std::uint32_t i = 0, j = 0;
  double overlap = 0, limit = 0;
};

/// A load on a body of a later thread, added to it after the contact pass.
struct spilled_load {
  std::uint32_t body;
  vec3 force, torque;
};

/// Where a thread's contact loops add their loads: the bodies' arrays for its own bodies, its
/// spills for later ones.
struct load_target {
  vec3* force;
  vec3* torque;
  std::uint32_t own_end;  ///< loads on bodies from here on are spilled
  std::vector<spilled_load>* spills;

  /// Takes f and t from the loads of body b (j's side of a pair).
  void subtract(std::uint32_t b, const vec3& f, const vec3& t) const noexcept {
    if (b < own_end) [[likely]] {
      force[b] -= f;
      torque[b] -= t;
    } else {
      spills->push_back({b, -f, -t});  // within the reserved capacity
    }
  }
};

/// What thread t owns: a range of bodies, the neighbour-list rows of their elements and the
/// wall contacts of those elements. A row's partners j > i may belong to bodies of later
/// threads; the loads on those are spilled. Bodies stored in spatial order keep the spills few.
template <class Report>
struct alignas(64) work_share {  // a cache line of its own: each thread writes its share
  index_range bodies, elements;
  double contact_seconds = 0;        ///< time in the contact pass since the last split
  std::vector<spilled_load> spills;  ///< capacity: the share's candidates on later bodies
  overlap_violation pair_violation, wall_violation;
  Report report;  ///< what the thread's part of a fused body pass learnt
};

template <class Report>
class work_split {
 public:
  using share_type = work_share<Report>;

  /// Load evaluations between two splits of the work when the lists are not rebuilt.
  static constexpr std::uint32_t evaluations_per_split = 64;

  unsigned threads() const noexcept { return team_.size(); }
  /// Sets the thread count (the caller splits the work again).
  void resize(unsigned n) { team_.resize(n); }

  /// Runs task(t) for every thread t.
  template <class Task>
  void in_parallel(Task& task) {
    team_.run(task);
  }

  share_type& share(unsigned t) noexcept { return shares_[t]; }
  const std::vector<share_type>& shares() const noexcept { return shares_; }

  /// Calls f(bodies, t) on every thread t with an even share of the `bodies`: the body passes
  /// cost the same for every body, unlike the contact pass, whose split follows its measured
  /// time (in a pour onto a floor the bottom bodies carry the contacts). Spills still pending
  /// from the last contact pass are first added onto `force` and `torque` by the thread that
  /// owns their body here: one task instead of two.
  template <class F>
  void for_bodies(std::uint32_t bodies, vec3* force, vec3* torque, F&& f) {
    const bool gather = pending_;
    auto task = [&](unsigned t) {
      const index_range r = share_of(bodies, threads(), t);
      if (gather) gather_spills(r, force, torque);
      f(r, t);
    };
    in_parallel(task);
    pending_ = false;
  }

  /// Runs task(share, t) on every thread t: the contact pass of a load evaluation. Each
  /// share's spills and overlap violations start empty; with several threads its time is
  /// measured (the times steer the next split). The spills are then pending until a body pass
  /// or gather_pending adds them.
  template <class Task>
  void contact_pass(Task&& task) {
    const bool timed = threads() > 1;
    auto run = [&](unsigned t) {
      using clock = std::chrono::steady_clock;
      share_type& share = shares_[t];
      const clock::time_point start = timed ? clock::now() : clock::time_point{};
      share.spills.clear();
      share.pair_violation = share.wall_violation = {};
      task(share, t);
      if (timed)
        share.contact_seconds += std::chrono::duration<double>(clock::now() - start).count();
    };
    in_parallel(run);
    pending_ = timed;
  }

  /// Adds the pending spills at once, if any.
  void gather_pending(std::uint32_t bodies, vec3* force, vec3* torque) {
    if (pending_) for_bodies(bodies, force, torque, [](index_range, unsigned) {});
  }

  /// Counts a load evaluation; true when the shares are due to be split again.
  bool split_due() noexcept {
    return threads() > 1 && ++evaluations_since_split_ > evaluations_per_split;
  }

  /// Forgets the measured times (the bodies were re-stored, so they describe other ranges).
  void forget_timings() noexcept {
    for (share_type& s : shares_) s.contact_seconds = 0;
  }

  /// Splits the bodies between the threads. The contact pass is most of a step and its cost
  /// per body varies across a bed (a touching contact costs several times a mere candidate),
  /// so the split follows the measured time: each thread's contact time since the last split,
  /// spread evenly over its bodies, gives a cost per body, and the new boundaries share that
  /// cost out evenly. The first split, and one after bodies were added, is even in bodies.
  /// Pending spills are added first onto force and torque: they belong to the old shares. Each
  /// share's spill list is reserved for its candidates on later bodies, so that the contact
  /// pass never allocates.
  template <class Bodies, class PairList>
  void split(const Bodies& body_store, const PairList& pairs, vec3* force, vec3* torque) {
    const auto bodies = static_cast<std::uint32_t>(body_store.size());
    gather_pending(bodies, force, torque);
    const auto rows = static_cast<std::uint32_t>(pairs.rows());
    double measured = 0;
    bool timed = shares_.size() == threads() && shares_.back().bodies.last == bodies;
    for (const share_type& share : shares_) {
      measured += share.contact_seconds;
      timed = timed && share.contact_seconds > 0;
    }
    cuts_.assign(threads() + 1, bodies);
    for (unsigned k = 0; k < threads(); ++k) {
      if (!timed) {
        cuts_[k] = share_of(bodies, threads(), k).first;
        continue;
      }
      double before = 0;  // time of the shares wholly below the k-th cut
      const double target = measured * k / threads();
      for (const share_type& share : shares_) {
        if (before + share.contact_seconds >= target) {
          const double fraction = (target - before) / share.contact_seconds;
          cuts_[k] = share.bodies.first + static_cast<std::uint32_t>(std::lround(
                                              fraction * (share.bodies.last - share.bodies.first)));
          break;
        }
        before += share.contact_seconds;
      }
    }
    shares_.resize(threads());
    auto assign = [&](unsigned t) {
      share_type& share = shares_[t];
      share.bodies = {cuts_[t], std::max(cuts_[t], cuts_[t + 1])};
      share.elements = {body_store.first_element(share.bodies.first),
                        body_store.first_element(share.bodies.last)};
      share.contact_seconds = 0;
      std::size_t spills = 0;  // the last share (the only one of a single thread) never spills
      if (share.bodies.last < bodies)
        for (std::uint32_t e = share.elements.first; e < std::min(share.elements.last, rows); ++e)
          for (std::uint32_t slot = pairs.row_begin(e); slot < pairs.row_end(e); ++slot)
            spills += body_store.body_of(pairs.neighbor(slot)) >= share.bodies.last;
      share.spills.clear();
      share.spills.reserve(spills);
    };
    in_parallel(assign);
    evaluations_since_split_ = 0;
  }

 private:
  /// Adds the loads spilled onto the bodies of r, from every thread's list in thread order (a
  /// body's spills come from the threads before its owner in the contact split; r need not be
  /// a share of that split).
  PEBBLE_HOT void gather_spills(index_range r, vec3* force, vec3* torque) const noexcept {
    for (const share_type& share : shares_)
      for (const spilled_load& s : share.spills)
        if (s.body >= r.first && s.body < r.last) {
          force[s.body] += s.force;
          torque[s.body] += s.torque;
        }
  }

  team_handle team_;
  std::vector<share_type> shares_{1};
  std::vector<std::uint32_t> cuts_;  // the split's boundaries, kept to reuse the buffer
  std::uint32_t evaluations_since_split_ = 0;
  bool pending_ = false;  ///< the last contact pass's spills are not yet added
};

}  // namespace pebble::detail
