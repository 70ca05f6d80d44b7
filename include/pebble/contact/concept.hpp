#pragma once
// What a contact law must provide. ContactLaw is the concept; check_contact_law<T>() states each
// requirement in its own static_assert so that a missing member is named in the error.
#include <pebble/contact/geometry.hpp>
#include <pebble/core/history.hpp>
#include <pebble/core/pair_coefficients.hpp>

#include <concepts>
#include <string_view>

namespace pebble::contact {

template <class T>
concept HasHistoryType = requires {
  typename T::history_type;
};

template <class T>
concept HasEvaluate = HasHistoryType<T> &&
    requires(const T law, const geometry& g, const pair_coefficients& p,
             typename T::history_type& h, double dt) {
  { law.evaluate(g, p, h, dt) }
  noexcept->std::same_as<force>;
};

template <class T>
concept HasEnergies = HasHistoryType<T> &&
    requires(const T law, const geometry& g, const pair_coefficients& p,
             const typename T::history_type& h) {
  { law.normal_energy(g, p) } -> std::convertible_to<double>;
  { law.tangential_energy(g, p, h) } -> std::convertible_to<double>;
};

template <class T>
concept ContactLaw = std::semiregular<T> && HasHistoryType<T> &&
    std::semiregular<typename T::history_type> && MirrorableHistory<typename T::history_type> &&
    HasEvaluate<T> && HasEnergies<T> && requires(const T law) {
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
  static_assert(HasEvaluate<T>,
                "a contact law needs: force evaluate(const geometry&, const pair_coefficients&, "
                "history_type&, double dt) const noexcept");
  static_assert(HasEnergies<T>,
                "a contact law needs normal_energy(geometry, pair_coefficients) and "
                "tangential_energy(geometry, pair_coefficients, history_type) for the ledger");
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
