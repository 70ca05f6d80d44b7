#pragma once
// How a step's work is shared between threads, and the one owner of the rule that no load
// spilled between threads outlives the step that spilled it. Body passes split the bodies
// evenly; the contact pass gives each thread a range of bodies (and the neighbour-list rows and
// wall contacts of their elements) split where the counted contact work is shared evenly. The
// split is a function of the scene's history, never of timings, and every sum runs in share
// order, so that a run on a given thread count repeats bit for bit.
// Loads on a later thread's bodies are spilled into the thread's list and added by the next
// body pass, or at once when no body pass follows (docs/design.md, "Threads"). It holds the team,
// the shares and their spills; the bodies' load arrays and the neighbour list are given to it.
#include <pebble/core/index_range.hpp>
#include <pebble/core/inline.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/detail/thread_team.hpp>

#include <algorithm>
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

  /// Keeps the first contact of i and j whose overlap exceeds limit.
  void note(std::uint32_t body_i, std::uint32_t body_j, double depth, double most) noexcept {
    if (found || depth <= most) return;
    *this = {true, body_i, body_j, depth, most};
  }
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
  /// The work of a touching contact in units of a candidate's (a distance test): the law,
  /// the rolling model and the loads cost several candidates.
  static constexpr double touching_work = 4;

  index_range bodies, elements;
  double contact_work = 0;           ///< work of the contact pass since the last split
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

  /// Runs task(t) for every share t, each on whichever thread claims it first.
  template <class Task>
  void in_parallel(Task& task) {
    team_.run(threads(), task);
  }

  share_type& share(unsigned t) noexcept { return shares_[t]; }
  const std::vector<share_type>& shares() const noexcept { return shares_; }

  /// Calls f(bodies, t) on every thread t with an even share of the `bodies`: the body passes
  /// cost the same for every body, unlike the contact pass, whose split follows its counted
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

  /// Runs task(share, t) on every share t: the contact pass of a load evaluation. Each
  /// share's spills and overlap violations start empty; task(share, t) returns the work it did
  /// (candidates plus share_type::touching_work per touching contact), which steers the next split.
  /// The spills are then pending until a body pass or gather_pending adds them.
  template <class Task>
  void contact_pass(Task&& task) {
    auto run = [&](unsigned t) {
      share_type& share = shares_[t];
      share.spills.clear();
      share.pair_violation = share.wall_violation = {};
      share.contact_work += task(share, t);
    };
    in_parallel(run);
    pending_ = threads() > 1;
  }

  /// Writes or reads the split (checkpoints: core/archive.hpp), so that a run continued on the
  /// same thread count splits as the uninterrupted one; read into another thread count it is
  /// dropped, and the caller splits anew. No spill is pending between steps.
  template <class Archive>
  void persist(Archive& a) {
    std::uint64_t shares = shares_.size(), threads = this->threads();
    a(threads, shares, evaluations_since_split_);
    if constexpr (Archive::loading) {
      a.require(shares <= 1024 && (shares == threads || shares == 1),
                "the work split does not match its thread count");
      restored_.assign(shares, {});
      for (auto& s : restored_) a(s.bodies, s.elements, s.contact_work, s.spill_capacity);
      restored_matches_ = threads == this->threads();
    } else {
      for (const share_type& s : shares_) {
        const std::uint64_t capacity = s.spills.capacity();
        a(s.bodies, s.elements, s.contact_work, capacity);
      }
    }
  }

  /// After reading a split: takes it over when it was written on this thread count (true),
  /// else leaves the caller to split anew (false). `bodies` and `elements` bound its ranges
  /// (a split made before bodies were added covers fewer; the next list build splits anew).
  template <class Archive>
  bool take_restored(const Archive& a, std::uint32_t bodies, std::uint32_t elements) {
    if (!restored_matches_) return false;
    std::uint32_t next = 0;
    for (const restored_share& s : restored_) {
      a.require(s.bodies.first == next && s.bodies.first <= s.bodies.last &&
                    s.elements.first <= s.elements.last && s.elements.last <= elements,
                "the work split's shares are not consecutive ranges");
      next = s.bodies.last;
    }
    a.require(next <= bodies, "the work split's shares name bodies that do not exist");
    shares_.resize(restored_.size());
    for (std::size_t t = 0; t < restored_.size(); ++t) {
      shares_[t].bodies = restored_[t].bodies;
      shares_[t].elements = restored_[t].elements;
      shares_[t].contact_work = restored_[t].contact_work;
      shares_[t].spills.clear();
      shares_[t].spills.reserve(static_cast<std::size_t>(
          std::min<std::uint64_t>(restored_[t].spill_capacity, elements * 64ull)));
    }
    pending_ = false;
    restored_.clear();
    return true;
  }

  /// Adds the pending spills at once, if any.
  void gather_pending(std::uint32_t bodies, vec3* force, vec3* torque) {
    if (pending_) for_bodies(bodies, force, torque, [](index_range, unsigned) {});
  }

  /// Counts a load evaluation; true when the shares are due to be split again.
  bool split_due() noexcept {
    return threads() > 1 && ++evaluations_since_split_ > evaluations_per_split;
  }

  /// Forgets the counted work (the bodies were re-stored, so it describes other ranges).
  void forget_work() noexcept {
    for (share_type& s : shares_) s.contact_work = 0;
  }

  /// Splits the bodies between the threads. The contact pass is most of a step and its cost
  /// per body varies across a bed (a touching contact costs several times a mere candidate),
  /// so the split follows the counted work: each share's contact work since the last split,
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
    double counted = 0;
    bool known = shares_.size() == threads() && shares_.back().bodies.last == bodies;
    for (const share_type& share : shares_) {
      counted += share.contact_work;
      known = known && share.contact_work > 0;
    }
    cuts_.assign(threads() + 1, bodies);
    for (unsigned k = 0; k < threads(); ++k) {
      if (!known) {
        cuts_[k] = share_of(bodies, threads(), k).first;
        continue;
      }
      double before = 0;  // time of the shares wholly below the k-th cut
      const double target = counted * k / threads();
      for (const share_type& share : shares_) {
        if (before + share.contact_work >= target) {
          const double fraction = (target - before) / share.contact_work;
          cuts_[k] = share.bodies.first + static_cast<std::uint32_t>(std::lround(
                                              fraction * (share.bodies.last - share.bodies.first)));
          break;
        }
        before += share.contact_work;
      }
    }
    shares_.resize(threads());
    auto assign = [&](unsigned t) {
      share_type& share = shares_[t];
      share.bodies = {cuts_[t], std::max(cuts_[t], cuts_[t + 1])};
      share.elements = {body_store.first_element(share.bodies.first),
                        body_store.first_element(share.bodies.last)};
      share.contact_work = 0;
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

  /// A share as a checkpoint holds it, until take_restored.
  struct restored_share {
    index_range bodies, elements;
    double contact_work = 0;
    std::uint64_t spill_capacity = 0;
  };

  team_handle team_;
  std::vector<share_type> shares_{1};
  std::vector<restored_share> restored_;
  bool restored_matches_ = false;
  std::vector<std::uint32_t> cuts_;  // the split's boundaries, kept to reuse the buffer
  std::uint32_t evaluations_since_split_ = 0;
  bool pending_ = false;  ///< the last contact pass's spills are not yet added
};

}  // namespace pebble::detail
