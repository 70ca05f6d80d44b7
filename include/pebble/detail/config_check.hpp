#pragma once
// Checks a policy bundle requirement by requirement, so that a wrong bundle fails with a
// sentence naming what is missing rather than with a substitution failure deep in the loops.
#include <pebble/config.hpp>
#include <pebble/contact/concept.hpp>
#include <pebble/core/lanes.hpp>
#include <pebble/integrate/concept.hpp>
#include <pebble/rolling/concept.hpp>
#include <pebble/shape/concept.hpp>
#include <pebble/state/body_store.hpp>
#include <pebble/wall/concept.hpp>

namespace pebble::detail {

template <class WallList>
struct wall_list_check {
  static constexpr bool is_walls = false;
};
template <class... Kinds>
struct wall_list_check<walls<Kinds...>> {
  static constexpr bool is_walls = true;
  static constexpr bool value = (wall::check_wall<Kinds>() && ... && true);
};

template <class Config>
constexpr bool check_config() {
  static_assert(
      requires { typename Config::contact; },
      "the config needs `using contact = ...` (derive it from pebble::defaults)");
  static_assert(
      requires { typename Config::rolling; },
      "the config needs `using rolling = ...` (derive it from pebble::defaults)");
  static_assert(
      requires { typename Config::shape; },
      "the config needs `using shape = ...` (derive it from pebble::defaults)");
  static_assert(
      requires { typename Config::integrator; },
      "the config needs `using integrator = ...` (derive it from pebble::defaults)");
  static_assert(
      requires { typename Config::walls; },
      "the config needs `using walls = pebble::walls<...>` (derive it from pebble::defaults)");
  static_assert(
      requires {
        { Config::energy_ledger } -> std::convertible_to<bool>;
      },
      "the config needs `static constexpr bool energy_ledger` (derive it from pebble::defaults)");
  static_assert(
      requires {
        { Config::vector_contacts } -> std::convertible_to<bool>;
      },
      "the config needs `static constexpr bool vector_contacts` (derive it from pebble::defaults)");
  static_assert(!Config::vector_contacts || PEBBLE_HAS_LANES,
                "vector_contacts = true needs xsimd (<xsimd/xsimd.hpp>, Debian's libxsimd-dev)");
  static_assert(contact::check_contact_law<typename Config::contact>());
  static_assert(rolling::check_rolling_model<typename Config::rolling>());
  static_assert(shape::check_shape<typename Config::shape>());
  static_assert(integrate::check_integrator<typename Config::integrator>());
  static_assert(
      requires { typename Config::rotation; },
      "the config needs `using rotation = ...` (derive it from pebble::defaults)");
  // The store checks the rotation scheme against its shape (state/clump_bodies.hpp): a sphere
  // simulator neither needs nor parses one.
  if constexpr (
      requires { typename Config::shape; } && requires { typename Config::integrator; })
    static_assert(state::HasBodyStore<typename Config::shape, typename Config::rotation,
                                      Config::integrator::keeps_previous_loads>,
                  "no body store is known for Config::shape: include the header of its store "
                  "(pebble/clumps.hpp for the clump shapes)");
  static_assert(wall_list_check<typename Config::walls>::is_walls,
                "Config::walls must be pebble::walls<Kind...>");
  static_assert(wall_list_check<typename Config::walls>::value);
  return true;
}

}  // namespace pebble::detail
