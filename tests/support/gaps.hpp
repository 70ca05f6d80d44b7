#pragma once
// The check every insertion test makes: no two bodies' elements overlap.
#include <algorithm>
#include <cstdint>

namespace pebble::test {

/// The smallest gap between elements of different bodies of sim (negative: an overlap), pair
/// by pair; 1e9 when there is no pair.
template <class Sim>
double smallest_element_gap(const Sim& sim) {
  const auto& b = sim.bodies();
  const auto& x = b.element_positions();
  const auto& r = b.element_radii();
  double gap = 1e9;
  for (std::uint32_t i = 0; i < x.size(); ++i)
    for (std::uint32_t j = i + 1; j < x.size(); ++j)
      if (b.body_of(i) != b.body_of(j)) gap = std::min(gap, (x[i] - x[j]).norm() - r[i] - r[j]);
  return gap;
}

}  // namespace pebble::test
