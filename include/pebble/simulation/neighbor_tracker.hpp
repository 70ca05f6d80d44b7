#pragma once
// Neighbour tracking: the element-pair list and the walls' candidate lists, the skin, the
// element positions at the last build and the test that calls for a rebuild (an element has
// moved half the skin, or a wall may have), and the spatial sort of the bodies that a build may
// start with. It holds the lists and their reference state; the bodies, the walls, the particle
// numbering and the thread team are given to it.
#include <pebble/core/index_range.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/detail/particle_numbering.hpp>
#include <pebble/neighbor/cell_grid.hpp>
#include <pebble/neighbor/verlet_list.hpp>
#include <pebble/state/reorder.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace pebble::detail {

/// Report is the bodies' advance_report: the largest squared displacement since the last build
/// and whether the state is still finite.
template <class History, class Report>
class neighbor_tracker {
 public:
  using pair_list_type = neighbor::verlet_list<History>;

  /// What check() found.
  enum class verdict { current, rebuild, non_finite };

  /// The skin [m] (validated by the caller); the lists are rebuilt at the next check. Zero
  /// until set: the first build then takes 0.2 times the mean element radius.
  void skin(double s) noexcept {
    skin_ = s;
    stale_ = true;
  }
  double skin() const noexcept { return skin_; }

  /// Steps between spatial sorts (0: never); see simulation::sort_interval.
  void sort_interval(std::uint64_t steps) noexcept { sort_interval_ = steps; }
  std::uint64_t sort_interval() const noexcept { return sort_interval_; }

  /// Bodies or walls were added or moved by hand: the lists describe another scene.
  void mark_stale() noexcept { stale_ = true; }
  /// True until the lists are built for the current scene.
  bool stale() const noexcept { return stale_; }

  /// Writes or reads the lists and their reference state (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(pairs_, reference_, moved_, skin_, wall_travel_, low_, high_, margin_, sort_interval_,
      last_sort_, builds_, displacement_known_, stale_);
  }

  const pair_list_type& pairs() const noexcept { return pairs_; }
  pair_list_type& pairs() noexcept { return pairs_; }
  std::uint64_t builds() const noexcept { return builds_; }

  /// Element positions at the last build, which a fused body pass measures its displacements
  /// from.
  const std::vector<vec3>& reference_positions() const noexcept { return reference_; }
  /// A fused body pass has measured the displacements since the last build.
  void measured(const Report& report) noexcept {
    moved_ = report;
    displacement_known_ = true;
  }
  /// What the last check found of the bodies' motion (the fused body pass's report, or its own
  /// measurement).
  const Report& motion() const noexcept { return moved_; }
  /// The centre of the elements' box at the last build.
  vec3 box_centre() const noexcept { return 0.5 * (low_ + high_); }
  /// A bound on the distance from `p` of any point that can touch an element before the next
  /// build [m]: to the farthest corner of the elements' box at the last build, grown by the
  /// largest radius and the skin (an element moves less than half the skin between builds).
  double reach_from(const vec3& p) const noexcept {
    const vec3 far = (p - low_).cwiseAbs().cwiseMax((p - high_).cwiseAbs());
    return far.norm() + margin_;
  }
  /// The walls moved by at most `travel` since the last call.
  void walls_moved(double travel) noexcept { wall_travel_ += travel; }

  /// Whether the lists still hold every pair that can touch: not when the scene changed, an
  /// element has moved more than half the skin since the last build, or the walls may have.
  /// Measures the displacements unless a fused body pass has; finds a non-finite state on the
  /// way (the caller names the particle).
  template <class Bodies>
  verdict check(const Bodies& bodies) noexcept {
    if (!displacement_known_) moved_ = measure(bodies);
    displacement_known_ = false;
    if (!moved_.finite) return verdict::non_finite;
    const bool due =
        stale_ || wall_travel_ > 0.5 * skin_ || moved_.largest_displacement2 > 0.25 * skin_ * skin_;
    return due ? verdict::rebuild : verdict::current;
  }

  /// Keeps only the bodies in the slots `kept` (ascending), carrying the histories of the
  /// contacts between them; the lists are rebuilt before the next evaluation.
  template <class Bodies, class Walls>
  void keep_only(Bodies& bodies, Walls& walls, particle_numbering& numbering,
                 const std::vector<std::uint32_t>& kept) {
    restore(bodies, walls, numbering, kept);
    reference_.resize(bodies.element_count());
    stale_ = true;
  }

  /// Rebuilds the lists at the current positions, first re-storing the bodies in spatial order
  /// when a sort is due at `step` (the caller must hold no load that names bodies by slot).
  /// The pair rows are found by the team's threads, and the walls' lists and the reference
  /// positions are shared out between them. Returns whether the bodies were re-stored.
  template <class Bodies, class Walls, class Team>
  bool rebuild(Bodies& bodies, Walls& walls, particle_numbering& numbering, std::uint64_t step,
               Team& team) {
    const auto& x = bodies.element_positions();
    const auto& r = bodies.element_radii();
    if (!(skin_ > 0)) {
      double sum = 0;
      for (double ri : r) sum += ri;
      skin_ = r.empty() ? 1.0 : 0.2 * sum / static_cast<double>(r.size());
    }
    const bool sort = sort_interval_ > 0 && bodies.size() > 0 &&
                      (!last_sort_ || step - *last_sort_ >= sort_interval_);
    if (sort) sort_bodies(bodies, walls, numbering, step);
    const unsigned threads = team.threads();
    pairs_.build(
        x, r, skin_,
        [&](std::uint32_t i) {
          const std::uint32_t b = bodies.body_of(i);
          return index_range{bodies.first_element(b), bodies.first_element(b + 1)};
        },
        threads, [&](auto& task) { team.in_parallel(task); });
    reference_.resize(x.size());
    auto walls_and_references = [&](unsigned t) {
      unsigned wall = 0;
      walls.for_each_set([&](auto& set) {
        for (std::size_t w = 0; w < set.walls.size(); ++w)
          if (wall++ % threads == t && set.enabled[w])
            set.candidates[w].build(set.walls[w], x, r, skin_);
      });
      const index_range part = share_of(static_cast<std::uint32_t>(x.size()), threads, t);
      std::copy(x.begin() + part.first, x.begin() + part.last, reference_.begin() + part.first);
    };
    team.in_parallel(walls_and_references);
    low_ = high_ = x.empty() ? vec3::Zero() : x[0];
    double largest = 0;
    for (std::size_t e = 0; e < x.size(); ++e) {
      low_ = low_.cwiseMin(x[e]);
      high_ = high_.cwiseMax(x[e]);
      largest = std::max(largest, r[e]);
    }
    margin_ = largest + skin_;
    wall_travel_ = 0;
    stale_ = false;
    ++builds_;
    return sort;
  }

 private:
  template <class Bodies>
  Report measure(const Bodies& bodies) const noexcept {
    const auto& x = bodies.element_positions();
    Report report;
    for (std::uint32_t e = 0; e < x.size(); ++e)
      report.largest_displacement2 =
          std::max(report.largest_displacement2, (x[e] - reference_[e]).squaredNorm());
    double checksum = 0;
    for (std::uint32_t b = 0; b < bodies.size(); ++b)
      checksum += bodies.velocity[b].sum() + bodies.angular_velocity_of(b).sum();
    report.finite = std::isfinite(checksum) && std::isfinite(report.largest_displacement2);
    return report;
  }

  /// Re-stores the bodies in the cell order of their centres (see simulation::sort_interval),
  /// renumbering the lists' pairs and candidates so that the build that follows keeps their
  /// histories.
  template <class Bodies, class Walls>
  void sort_bodies(Bodies& bodies, Walls& walls, particle_numbering& numbering,
                   std::uint64_t step) {
    double largest = 0;
    for (double ri : bodies.element_radii()) largest = std::max(largest, ri);
    neighbor::cell_grid grid;  // rare: its buffers are not worth keeping between sorts
    grid.build(bodies.position, 2 * largest + skin_);
    restore(bodies, walls, numbering, grid.cell_order());
    last_sort_ = step;
  }

  /// Stores the bodies so that slot k holds old slot old_of_new[k] (slots left out are
  /// dropped), with the lists' pairs, candidates and histories renumbered to match.
  template <class Bodies, class Walls>
  void restore(Bodies& bodies, Walls& walls, particle_numbering& numbering,
               const std::vector<std::uint32_t>& old_of_new) {
    const std::size_t elements = bodies.element_count();
    std::vector<std::uint32_t> element_old_of_new;
    bodies.reorder(old_of_new, element_old_of_new);
    const std::vector<std::uint32_t> new_of_old = state::inverse(element_old_of_new, elements);
    pairs_.renumber(new_of_old);
    walls.for_each_set([&](auto& set) {
      for (auto& candidates : set.candidates) candidates.renumber(new_of_old);
    });
    numbering.reorder(old_of_new);
  }

  pair_list_type pairs_;
  std::vector<vec3> reference_;  ///< element positions at the last build
  Report moved_;
  double skin_ = 0;
  double wall_travel_ = 0;  ///< a bound on every wall's travel since the last build
  vec3 low_ = vec3::Zero(), high_ = vec3::Zero();  ///< the elements' box at the last build
  double margin_ = 0;  ///< the largest radius plus the skin at the last build
  std::uint64_t sort_interval_ = 1000;
  std::optional<std::uint64_t> last_sort_;  ///< the step of the last sort; none yet
  std::uint64_t builds_ = 0;
  bool displacement_known_ = false;
  bool stale_ = true;
};

}  // namespace pebble::detail
