#pragma once
// Storage for the wall kinds a configuration lists, one set per kind. An empty list is an empty
// tuple: no bytes and, because every loop is a fold over the kinds, no code.
#include <pebble/config.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/detail/wall_load.hpp>
#include <pebble/neighbor/wall_list.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <vector>

namespace pebble {

/// Handle of a wall of kind Kind within its simulation.
template <class Kind>
struct wall_id {
  std::uint32_t index = 0;
};

namespace detail {

template <class Kind, class History>
struct wall_set {
  using kind = Kind;
  std::vector<Kind> walls;
  std::vector<std::uint32_t> material;
  std::vector<wall_load> load;         ///< what the elements exert on each wall
  std::vector<wall_load> thread_load;  ///< each thread's part: thread t, wall w at t * walls + w
  std::vector<neighbor::wall_list<History>> candidates;
  std::vector<std::uint8_t>
      enabled;  ///< 0: the wall touches nothing (simulation::set_wall_enabled)
};

template <class History, class WallList>
struct wall_store;

template <class History, class... Kinds>
struct wall_store<History, walls<Kinds...>> {
  [[no_unique_address]] std::tuple<wall_set<Kinds, History>...> sets;

  template <class Kind>
  static constexpr bool lists = (std::is_same_v<Kind, Kinds> || ...);

  template <class F>
  void for_each_set(F&& f) {
    std::apply([&](auto&... s) { (f(s), ...); }, sets);
  }
  template <class F>
  void for_each_set(F&& f) const {
    std::apply([&](const auto&... s) { (f(s), ...); }, sets);
  }
  /// Moves every wall by its motion over h; returns a bound on every wall's travel (the
  /// largest), which is all the neighbour lists' skin test needs.
  double advance(double h) noexcept {
    double fastest = 0;
    for_each_set([&](auto& set) {
      for (auto& w : set.walls) {
        fastest = std::max(fastest, w.displacement(h));
        w.advance(h);
      }
    });
    return fastest;
  }

  /// Gives each of `threads` threads its own zeroed load per wall.
  void share_loads(unsigned threads) {
    for_each_set(
        [&](auto& set) { set.thread_load.assign(threads * set.walls.size(), wall_load{}); });
  }

  /// Each wall's load: the sum of the threads' parts, in thread order.
  void gather_loads(unsigned threads) noexcept {
    for_each_set([&](auto& set) {
      const std::size_t walls = set.walls.size();
      for (std::size_t w = 0; w < walls; ++w) {
        set.load[w] = set.thread_load[w];
        for (unsigned t = 1; t < threads; ++t) set.load[w] += set.thread_load[t * walls + w];
      }
    });
  }

  template <class Kind>
  wall_set<Kind, History>& get() noexcept {
    return std::get<wall_set<Kind, History>>(sets);
  }
  template <class Kind>
  const wall_set<Kind, History>& get() const noexcept {
    return std::get<wall_set<Kind, History>>(sets);
  }
};

}  // namespace detail
}  // namespace pebble
