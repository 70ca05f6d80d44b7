#pragma once
// What a rolling model must provide; check_rolling_model<T>() names each missing member.
#include <pebble/core/history.hpp>
#include <pebble/rolling/geometry.hpp>

#include <concepts>
#include <string_view>

namespace pebble::rolling {

template <class T>
concept HasActiveFlag = requires {
  { T::active } -> std::convertible_to<bool>;
};

/// The model's own pair constants and how they follow from two materials and their pair
/// parameters (an empty struct when it has none).
template <class T>
concept HasCoefficients = requires(const T model, const resolved_material& m,
                                   const pair_parameters& p) {
  typename T::coefficients;
  { model.derive(m, m, p) } -> std::same_as<typename T::coefficients>;
};

template <class T>
concept HasTorque = HasCoefficients<T> &&
    requires(const T model, const geometry& g, const typename T::coefficients& c,
             typename T::history_type& h) {
  { model.evaluate(g, c, h) }
  noexcept->std::same_as<torque>;
};

template <class T>
concept RollingModel = std::semiregular<T> && requires {
  typename T::history_type;
} && MirrorableHistory<typename T::history_type> && HasActiveFlag<T> && HasCoefficients<T> &&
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
  static_assert(HasCoefficients<T>,
                "a rolling model needs its pair constants: a type `coefficients` (empty if none) "
                "and coefficients derive(const resolved_material&, const resolved_material&, "
                "const pair_parameters&) const");
  if constexpr (HasActiveFlag<T>)
    static_assert(!T::active || HasTorque<T>,
                  "an active rolling model needs: torque evaluate(const geometry&, const "
                  "coefficients&, history_type&) const noexcept");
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
