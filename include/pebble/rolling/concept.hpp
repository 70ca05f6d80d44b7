#pragma once
// What a rolling model must provide; check_rolling_model<T>() names each missing member.
#include <pebble/core/history.hpp>
#include <pebble/core/pair_coefficients.hpp>
#include <pebble/rolling/geometry.hpp>

#include <concepts>
#include <string_view>

namespace pebble::rolling {

template <class T>
concept HasActiveFlag = requires {
  { T::active } -> std::convertible_to<bool>;
};

template <class T>
concept HasTorque = requires(const T model, const geometry& g, const pair_coefficients& p,
                             typename T::history_type& h) {
  { model.evaluate(g, p, h) }
  noexcept->std::same_as<torque>;
};

template <class T>
concept RollingModel = std::semiregular<T> && requires {
  typename T::history_type;
} && MirrorableHistory<typename T::history_type> && HasActiveFlag<T> &&
    (!T::active || HasTorque<T>)&&requires(const T model) {
  { T::name } -> std::convertible_to<std::string_view>;
  model.validate();
};

template <class T>
constexpr bool check_rolling_model() {
  static_assert(std::semiregular<T>,
                "a rolling model must be a regular value type (its parameters)");
  static_assert(
      requires { typename T::history_type; },
      "a rolling model must name its per-contact history_type (no_history if none)");
  if constexpr (requires { typename T::history_type; })
    static_assert(MirrorableHistory<typename T::history_type>,
                  "a rolling model's history_type needs void mirror() noexcept: the history "
                  "seen from the other body (re-sorting the bodies may swap a pair's sides)");
  static_assert(HasActiveFlag<T>,
                "a rolling model needs static constexpr bool active (false compiles it away)");
  if constexpr (HasActiveFlag<T>)
    static_assert(!T::active || HasTorque<T>,
                  "an active rolling model needs: torque evaluate(const geometry&, const "
                  "pair_coefficients&, history_type&) const noexcept");
  static_assert(
      requires {
        { T::name } -> std::convertible_to<std::string_view>;
      },
      "a rolling model needs static constexpr std::string_view name");
  static_assert(
      requires(const T model) { model.validate(); },
      "a rolling model needs validate() const, throwing invalid_parameter on bad values");
  return true;
}

}  // namespace pebble::rolling
