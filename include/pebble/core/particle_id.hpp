#pragma once
// Handles of particles. A particle keeps the handle add() returned for the whole run, while its
// storage slot may change (simulation::sort_interval); particles are numbered 0, 1, ... in the
// order they were added, so a handle can also be made from that number.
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

/// The handles of particles 0 to count - 1, in order: `for (particle_id p : sim.particles())`.
class particle_range {
 public:
  class iterator {
   public:
    using value_type = particle_id;
    using difference_type = std::ptrdiff_t;
    iterator() = default;
    explicit iterator(std::uint32_t i) noexcept : i_(i) {}
    particle_id operator*() const noexcept { return {i_}; }
    iterator& operator++() noexcept {
      ++i_;
      return *this;
    }
    iterator operator++(int) noexcept { return iterator(i_++); }
    friend bool operator==(iterator, iterator) = default;

   private:
    std::uint32_t i_ = 0;
  };

  explicit particle_range(std::uint32_t count) noexcept : count_(count) {}
  iterator begin() const noexcept { return iterator(0); }
  iterator end() const noexcept { return iterator(count_); }
  std::uint32_t size() const noexcept { return count_; }

 private:
  std::uint32_t count_;
};

}  // namespace pebble
