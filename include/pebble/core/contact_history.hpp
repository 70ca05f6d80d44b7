#pragma once
// The per-contact history of a simulator: the product of its policies' history types, what
// simulation::pair_history returns. A policy without history contributes an empty member that
// takes no bytes. With a batch for T (core/lanes.hpp) it holds one contact's history per lane:
// a policy's history written as a template over its number type, basic_h<double>, becomes
// basic_h<T>; an empty history stays as it is.
#include <type_traits>

namespace pebble {

template <class History, class T>
struct history_with_number {
  static_assert(std::is_same_v<T, double> || std::is_empty_v<History>,
                "a history with state must be a template over its number type (H<double>) to "
                "run in lanes");
  using type = History;
};
template <template <class> class History, class T>
struct history_with_number<History<double>, T> {
  using type = History<T>;
};
template <class History, class T>
using history_with_number_t = typename history_with_number<History, T>::type;

template <class Contact, class Rolling, class T = double>
struct contact_history {
  history_with_number_t<typename Contact::history_type, T> contact{};
  [[no_unique_address]] history_with_number_t<typename Rolling::history_type, T> rolling{};

  /// The history seen from the other body of the pair (see contact::tangential_spring).
  void mirror() noexcept {
    contact.mirror();
    rolling.mirror();
  }
};

}  // namespace pebble
