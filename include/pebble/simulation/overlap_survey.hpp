#pragma once
// The survey of a scene's contacts after it changed: the fastest speed the contact springs'
// energy could give a pair when released, sqrt(2 U / m*) (a scale of the runaway guard,
// simulation/runaway_guard.hpp), and the contacts that start deeper than deep_overlap times R*
// (bodies placed into each other), of which the deepest is named in a warning. The simulation
// gives it each touching contact; it holds what it found.
#include <pebble/core/error.hpp>
#include <pebble/detail/contact_kernel.hpp>
#include <pebble/detail/particle_numbering.hpp>
#include <pebble/observe/energy_ledger.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace pebble::detail {

class overlap_survey {
 public:
  static constexpr double deep_overlap = 0.05;

  /// A touching contact between bodies i and j (contact_record::wall for a wall) with the
  /// energy `energy` [J] in its normal spring.
  void add(const contact_frame& f, double energy, std::uint32_t i, std::uint32_t j) noexcept {
    const double release = std::sqrt(2 * energy / f.effective_mass);
    fastest_ = std::max(fastest_, release);
    const double depth = f.overlap / f.effective_radius;
    if (!(depth > deep_overlap)) return;
    ++deep_;
    if (depth <= worst_) return;
    worst_ = depth;
    first_ = i;
    second_ = j;
    speed_ = release;
  }

  /// The fastest release speed of any contact [m/s].
  double fastest_release() const noexcept { return fastest_; }
  bool found_deep() const noexcept { return deep_ > 0; }

  /// The warning about the deep contacts (when found_deep()), naming particles by number.
  std::string warning(const particle_numbering& numbering) const {
    const std::string other = second_ == contact_record::wall
                                  ? std::string("a wall")
                                  : concat("particle #", numbering.particle_at(second_));
    return concat(deep_, " contacts start deeper than ", deep_overlap,
                  " of their effective radius; the deepest, particle #",
                  numbering.particle_at(first_), " with ", other, ", by ", worst_,
                  " of it: released, its spring would part them at about ", speed_,
                  " m/s (place the bodies apart, or let them settle with a small step)");
  }

 private:
  std::size_t deep_ = 0;
  double worst_ = 0, speed_ = 0, fastest_ = 0;
  std::uint32_t first_ = 0, second_ = 0;
};

}  // namespace pebble::detail
