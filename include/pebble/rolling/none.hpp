#pragma once
// No rolling resistance: no torque, no per-contact storage, and (because `active` is false) no
// code in the force loop.
#include <pebble/core/materials.hpp>
#include <pebble/rolling/geometry.hpp>

#include <string_view>

namespace pebble::rolling {

struct none {
  using history_type = no_history;
  static constexpr bool active = false;
  static constexpr std::string_view name = "none";
  void validate() const noexcept {}

  struct coefficients {};
  coefficients derive(const resolved_material&, const resolved_material&,
                      const pair_parameters&) const noexcept {
    return {};
  }
};

}  // namespace pebble::rolling
