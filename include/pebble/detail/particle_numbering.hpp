#pragma once
// Particle indices against storage slots. A particle keeps the index add_* returned for the
// whole run; the spatial sort of the bodies moves it between slots.
#include <pebble/state/reorder.hpp>

#include <cstdint>
#include <vector>

namespace pebble::detail {

class particle_numbering {
 public:
  /// A new particle, stored in the slot after the last; its index is its slot.
  std::uint32_t add() {
    const auto added = static_cast<std::uint32_t>(particle_in_slot_.size());
    slot_of_particle_.push_back(added);
    particle_in_slot_.push_back(added);
    return added;
  }

  std::uint32_t slot_of(std::uint32_t particle) const noexcept {
    return slot_of_particle_[particle];
  }
  std::uint32_t particle_at(std::uint32_t slot) const noexcept { return particle_in_slot_[slot]; }

  /// The bodies were re-stored so that slot k holds what slot old_of_new[k] held.
  void reorder(const std::vector<std::uint32_t>& old_of_new) {
    state::reorder(old_of_new, particle_in_slot_);
    slot_of_particle_ = state::inverse(particle_in_slot_);
  }

 private:
  std::vector<std::uint32_t> slot_of_particle_, particle_in_slot_;
};

}  // namespace pebble::detail
