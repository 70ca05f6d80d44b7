#pragma once
// The per-contact history of a simulator: the product of its policies' history types, what
// simulation::pair_history returns. A policy without history contributes an empty member that
// takes no bytes.
namespace pebble {

template <class Contact, class Rolling>
struct contact_history {
  typename Contact::history_type contact{};
  [[no_unique_address]] typename Rolling::history_type rolling{};

  /// The history seen from the other body of the pair (see contact::tangential_spring).
  void mirror() noexcept {
    contact.mirror();
    rolling.mirror();
  }
};

}  // namespace pebble
