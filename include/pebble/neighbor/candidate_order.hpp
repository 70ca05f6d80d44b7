#pragma once
// The two operations a wall's candidate list (neighbor/wall_list.hpp, neighbor/mesh_list.hpp)
// does on its ascending element indices: find the candidates of a range of elements, and the
// order that puts them back in ascending order after the elements are renumbered.
#include <pebble/core/index_range.hpp>
#include <pebble/state/reorder.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace pebble::neighbor {

/// The positions in the ascending `candidates` of the elements in `elements`.
inline index_range candidates_within(const std::vector<std::uint32_t>& candidates,
                                     index_range elements) noexcept {
  const auto position = [&](std::uint32_t e) {
    return static_cast<std::uint32_t>(std::lower_bound(candidates.begin(), candidates.end(), e) -
                                      candidates.begin());
  };
  return {position(elements.first), position(elements.last)};
}

/// The candidates' positions in the ascending order of their new element indices
/// new_of_old[e], leaving out the candidates whose element was dropped (state::dropped).
inline std::vector<std::uint32_t> renumbered_order(const std::vector<std::uint32_t>& candidates,
                                                   const std::vector<std::uint32_t>& new_of_old) {
  std::vector<std::uint32_t> order;
  order.reserve(candidates.size());
  for (std::uint32_t k = 0; k < candidates.size(); ++k)
    if (new_of_old[candidates[k]] != state::dropped) order.push_back(k);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return new_of_old[candidates[a]] < new_of_old[candidates[b]];
  });
  return order;
}

}  // namespace pebble::neighbor
