#pragma once
// What a contact law must provide. ContactLaw is the concept; check_contact_law<T>() states each
// requirement in its own static_assert so that a missing member is named in the error.
#include <pebble/contact/geometry.hpp>
#include <pebble/core/history.hpp>
#include <pebble/core/materials.hpp>

#include <concepts>
#include <string_view>

namespace pebble::contact {

template <class T>
concept HasHistoryType = requires {
  typename T::history_type;
};

/// The law's own pair constants and how they follow from two materials and their pair
/// parameters (computed once per material pair; core/pair_table.hpp stores them).
template <class T>
concept HasCoefficients = requires(const T law, const resolved_material& m,
                                   const pair_parameters& p) {
  typename T::coefficients;
  { law.derive(m, m, p) } -> std::same_as<typename T::coefficients>;
};

template <class T>
concept HasEvaluate = HasHistoryType<T> && HasCoefficients<T> &&
    requires(const T law, const geometry& g, const typename T::coefficients& c,
             typename T::history_type& h, double dt) {
  { law.evaluate(g, c, h, dt) }
  noexcept->std::same_as<force>;
};

template <class T>
concept HasEnergies = HasHistoryType<T> && HasCoefficients<T> &&
    requires(const T law, const geometry& g, const typename T::coefficients& c,
             const typename T::history_type& h) {
  { law.normal_energy(g, c) } -> std::convertible_to<double>;
  { law.tangential_energy(g, c, h) } -> std::convertible_to<double>;
};

template <class T>
concept ContactLaw = std::semiregular<T> && HasHistoryType<T> &&
    std::semiregular<typename T::history_type> && MirrorableHistory<typename T::history_type> &&
    HasCoefficients<T> && HasEvaluate<T> && HasEnergies<T> && requires(const T law) {
  { T::name } -> std::convertible_to<std::string_view>;
  law.validate();
};

template <class T>
constexpr bool check_contact_law() {
  static_assert(std::semiregular<T>, "a contact law must be a regular value type (its parameters)");
  static_assert(HasHistoryType<T>, "a contact law must name its per-contact history_type");
  if constexpr (HasHistoryType<T>)
    static_assert(MirrorableHistory<typename T::history_type>,
                  "a contact law's history_type needs void mirror() noexcept: the history seen "
                  "from the other body (re-sorting the bodies may swap a pair's sides)");
  static_assert(HasCoefficients<T>,
                "a contact law needs its pair constants: a type `coefficients` and coefficients "
                "derive(const resolved_material&, const resolved_material&, const "
                "pair_parameters&) const");
  static_assert(HasEvaluate<T>,
                "a contact law needs: force evaluate(const geometry&, const coefficients&, "
                "history_type&, double dt) const noexcept (dt: the time step)");
  static_assert(HasEnergies<T>,
                "a contact law needs normal_energy(geometry, coefficients) and "
                "tangential_energy(geometry, coefficients, history_type) for the ledger");
  static_assert(
      requires {
        { T::name } -> std::convertible_to<std::string_view>;
      },
      "a contact law needs static constexpr std::string_view name");
  static_assert(
      requires(const T law) { law.validate(); },
      "a contact law needs validate() const, throwing invalid_parameter on bad values");
  return true;
}

}  // namespace pebble::contact
