#pragma once
// Particle indices against storage slots. A particle keeps the index add_* returned for the
// whole run; the spatial sort of the bodies moves it between slots, and a removed particle's
// index is not given out again.
#include <pebble/state/reorder.hpp>

#include <cstdint>
#include <vector>

namespace pebble::detail {

class particle_numbering {
 public:
  /// A new particle, stored in the slot after the last; numbers count every particle ever added.
  std::uint32_t add() {
    const auto number = static_cast<std::uint32_t>(slot_of_particle_.size());
    slot_of_particle_.push_back(static_cast<std::uint32_t>(particle_in_slot_.size()));
    particle_in_slot_.push_back(number);
    present_.push_back(number);
    return number;
  }

  /// Writes or reads the numbering (checkpoints: core/archive.hpp); reading checks that the
  /// slots and numbers are each other's inverse and that `slots` bodies are stored.
  template <class Archive>
  void persist(Archive& a, std::size_t slots) {
    a(slot_of_particle_, particle_in_slot_, present_);
    bool consistent = particle_in_slot_.size() == slots && present_.size() == slots;
    for (std::uint32_t s = 0; consistent && s < particle_in_slot_.size(); ++s)
      consistent = particle_in_slot_[s] < slot_of_particle_.size() &&
                   slot_of_particle_[particle_in_slot_[s]] == s;
    a.require(consistent, "the particle numbers and storage slots do not match");
  }

  /// Numbers ever given out (present or removed).
  std::uint32_t issued() const noexcept {
    return static_cast<std::uint32_t>(slot_of_particle_.size());
  }
  bool present(std::uint32_t particle) const noexcept {
    return particle < issued() && slot_of_particle_[particle] != state::dropped;
  }
  std::uint32_t slot_of(std::uint32_t particle) const noexcept {
    return slot_of_particle_[particle];
  }
  std::uint32_t particle_at(std::uint32_t slot) const noexcept { return particle_in_slot_[slot]; }
  /// The particles present, ascending.
  const std::vector<std::uint32_t>& present_particles() const noexcept { return present_; }

  /// The bodies were re-stored so that slot k holds what slot old_of_new[k] held; the slots
  /// old_of_new leaves out were removed.
  void reorder(const std::vector<std::uint32_t>& old_of_new) {
    const bool removes = old_of_new.size() < particle_in_slot_.size();
    state::reorder(old_of_new, particle_in_slot_);
    slot_of_particle_.assign(slot_of_particle_.size(), state::dropped);
    for (std::uint32_t slot = 0; slot < particle_in_slot_.size(); ++slot)
      slot_of_particle_[particle_in_slot_[slot]] = slot;
    if (removes)
      std::erase_if(present_,
                    [&](std::uint32_t p) { return slot_of_particle_[p] == state::dropped; });
  }

 private:
  std::vector<std::uint32_t> slot_of_particle_, particle_in_slot_, present_;
};

}  // namespace pebble::detail
