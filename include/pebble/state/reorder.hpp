#pragma once
// Re-storing per-body arrays in a new order (the spatial sort of the bodies).
#include <cstdint>
#include <type_traits>
#include <vector>

namespace pebble::state {

/// Each array's entry k becomes its old entry old_of_new[k].
template <class... T>
void reorder(const std::vector<std::uint32_t>& old_of_new, std::vector<T>&... arrays) {
  const auto one = [&](auto& v) {
    std::remove_reference_t<decltype(v)> out;
    out.reserve(v.size());
    for (std::uint32_t old : old_of_new) out.push_back(v[old]);
    v.swap(out);
  };
  (one(arrays), ...);
}

}  // namespace pebble::state
