#pragma once
// Storage for the wall kinds a configuration lists, one set per kind. An empty list is an empty
// tuple: no bytes and, because every loop is a fold over the kinds, no code.
#include <pebble/config.hpp>
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/detail/wall_drive.hpp>
#include <pebble/detail/wall_load.hpp>
#include <pebble/neighbor/mesh_list.hpp>
#include <pebble/neighbor/wall_list.hpp>
#include <pebble/wall/mesh.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace pebble {

/// Handle of a wall of kind Kind within its simulation.
template <class Kind>
struct wall_id {
  std::uint32_t index = 0;
};

namespace detail {

/// A wall's candidate list: a mesh's lists several contacts per element (neighbor/mesh_list.hpp),
/// every other kind's one.
template <class Kind, class History>
using candidate_list =
    std::conditional_t<std::is_same_v<Kind, wall::mesh>, neighbor::mesh_list<History>,
                       neighbor::wall_list<History>>;

template <class Kind, class History>
struct wall_set {
  using kind = Kind;
  std::vector<Kind> walls;
  std::vector<std::uint32_t> material;
  std::vector<wall_load> load;         ///< what the elements exert on each wall
  std::vector<wall_load> thread_load;  ///< each lane's part: lane t, wall w at t * walls + w
  std::vector<candidate_list<Kind, History>> candidates;
  std::vector<wall_drive> drive;      ///< each wall's whole-body motion
  std::vector<std::uint8_t> removed;  ///< 1: simulation::remove_wall took it out for good
  std::vector<std::uint8_t>
      enabled;  ///< 0: the wall touches nothing (simulation::set_wall_enabled)

  /// Writes or reads the walls, their loads, candidates and motion state (checkpoints:
  /// core/archive.hpp). The walls' geometry and motion state come from the archive; what is
  /// code (motion functions, a mesh's triangles) stays the reader's own, so the reader must
  /// hold the same walls: as many of this kind, with the same kinds of motion.
  template <class Archive>
  void persist(Archive& a) {
    std::uint64_t count = walls.size();
    a(count);
    if constexpr (Archive::loading)
      if (count != walls.size())
        a.fail(pebble::detail::concat("it holds ", count, " walls of kind ", Kind::name,
                                      ", the simulation ", walls.size(),
                                      "; add the same walls before loading"));
    for (Kind& w : walls)
      a(w);  // in place: the count is the reader's, and a kind may have no
             // default state
    a(material, load, candidates, drive, removed, enabled);
    a.require(material.size() == count && load.size() == count && candidates.size() == count &&
                  drive.size() == count && removed.size() == count && enabled.size() == count,
              "a wall kind's arrays differ in length");
  }

  /// Appends a wall made of material `mat`, enabled, standing still, with no contacts.
  void add(Kind wall, std::uint32_t mat) {
    walls.push_back(std::move(wall));
    material.push_back(mat);
    load.emplace_back();
    candidates.emplace_back();
    enabled.push_back(1);
    drive.emplace_back();
    removed.push_back(0);
  }

  /// Wall index `index`, refused (naming the function `where`) when it names no wall or a
  /// removed one.
  std::uint32_t checked(std::uint32_t index, std::string_view where) const {
    if (index >= walls.size())
      throw invalid_parameter(pebble::detail::concat(where, ": ", Kind::name, " #", index,
                                                     " is outside the allowed range [0, ",
                                                     walls.size(), ")"));
    if (removed[index])
      throw invalid_parameter(
          pebble::detail::concat(where, ": ", Kind::name, " #", index, " has been removed"));
    return index;
  }

  /// Wall w touches nothing from now on: its contacts, their histories and its load go.
  void disable(std::size_t w) noexcept {
    candidates[w].clear();
    load[w] = {};
    enabled[w] = 0;
  }

  /// Torque of the elements' contact forces on wall w about `about` in the last evaluation.
  vec3 torque_about(std::size_t w, const vec3& about) const noexcept {
    return load[w].torque - about.cross(load[w].force);
  }

  /// The velocity of wall w's surface at x: the whole wall's motion and the kind's own.
  vec3 velocity_at(std::size_t w, const vec3& x) const noexcept {
    return drive[w].velocity().at(x) + walls[w].velocity_at(x);
  }
  vec3 angular_velocity(std::size_t w) const noexcept {
    return drive[w].velocity().angular + walls[w].angular_velocity();
  }
};

template <class History, class WallList>
struct wall_store;

template <class History, class... Kinds>
struct wall_store<History, walls<Kinds...>> {
  [[no_unique_address]] std::tuple<wall_set<Kinds, History>...> sets;

  template <class Kind>
  static constexpr bool lists = (std::is_same_v<Kind, Kinds> || ...);

  template <class Archive>
  void persist(Archive& a) {
    for_each_set([&](auto& set) { set.persist(a); });
  }

  /// The kinds' names, comma-separated, in the order the config lists them.
  static std::string kind_names() {
    std::string names;
    ((names += (names.empty() ? "" : ","), names += Kinds::name), ...);
    return names;
  }

  template <class F>
  void for_each_set(F&& f) {
    std::apply([&](auto&... s) { (f(s), ...); }, sets);
  }
  template <class F>
  void for_each_set(F&& f) const {
    std::apply([&](const auto&... s) { (f(s), ...); }, sets);
  }
  /// Moves every wall by its motion over h; returns a bound on how far any wall point that
  /// can touch an element travelled (the largest), which is all the neighbour lists' skin test
  /// needs. `reach` bounds the elements' distance from any point p: reach(p) [m].
  template <class Reach>
  double advance(double h, Reach&& reach) {
    double fastest = 0;
    for_each_set([&](auto& set) {
      using kind = typename std::decay_t<decltype(set)>::kind;
      for (std::size_t w = 0; w < set.walls.size(); ++w) {
        wall_drive& drive = set.drive[w];
        if (!drive.moving()) continue;
        const wall::rigid_step step = drive.advance(h, set.load[w].force, kind::name, w);
        set.walls[w].move(step);
        // A point at distance rho from the pivot travels at most |shift| + rho |turn|.
        const double turned = drive.last_turn();
        fastest =
            std::max(fastest, step.shift.norm() + (turned > 0 ? turned * reach(step.pivot) : 0));
      }
    });
    return fastest;
  }

  /// Gives each of the work split's `lanes` its own zeroed load per wall.
  void share_loads(unsigned lanes) {
    for_each_set([&](auto& set) { set.thread_load.assign(lanes * set.walls.size(), wall_load{}); });
  }

  /// Each wall's load: the sum of the lanes' parts, in lane order.
  void gather_loads(unsigned lanes) noexcept {
    for_each_set([&](auto& set) {
      const std::size_t walls = set.walls.size();
      for (std::size_t w = 0; w < walls; ++w) {
        set.load[w] = set.thread_load[w];
        for (unsigned t = 1; t < lanes; ++t) set.load[w] += set.thread_load[t * walls + w];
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
