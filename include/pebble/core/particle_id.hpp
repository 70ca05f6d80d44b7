#pragma once
// Handles of particles. A particle keeps the handle add() returned for the whole run, while its
// storage slot may change (simulation::sort_interval); particles are numbered 0, 1, ... in the
// order they were added, so a handle can also be made from that number. Removed particles'
// numbers are not reused.
#include <compare>
#include <cstdint>
#include <iterator>
#include <ostream>

namespace pebble {

struct particle_id {
  std::uint32_t index = 0;
  friend auto operator<=>(particle_id, particle_id) = default;
  friend std::ostream& operator<<(std::ostream& out, particle_id p) { return out << p.index; }
};

/// The handles of the particles present, ascending: `for (particle_id p : sim.particles())`.
/// Particles are numbered in the order they were added; a removed particle's number is not
/// reused, so after removals the numbers have gaps.
class particle_range {
 public:
  class iterator {
   public:
    using value_type = particle_id;
    using difference_type = std::ptrdiff_t;
    iterator() = default;
    explicit iterator(const std::uint32_t* at) noexcept : at_(at) {}
    particle_id operator*() const noexcept { return {*at_}; }
    iterator& operator++() noexcept {
      ++at_;
      return *this;
    }
    iterator operator++(int) noexcept { return iterator(at_++); }
    friend bool operator==(iterator, iterator) = default;

   private:
    const std::uint32_t* at_ = nullptr;
  };

  /// The numbers in [first, last), ascending.
  particle_range(const std::uint32_t* first, const std::uint32_t* last) noexcept
      : first_(first), last_(last) {}
  iterator begin() const noexcept { return iterator(first_); }
  iterator end() const noexcept { return iterator(last_); }
  std::uint32_t size() const noexcept { return static_cast<std::uint32_t>(last_ - first_); }

 private:
  const std::uint32_t* first_;
  const std::uint32_t* last_;
};

}  // namespace pebble
