#pragma once
// Re-storing per-body arrays in a new order (the spatial sort of the bodies), and the
// permutations that describe it.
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

/// The inverse of a permutation: inverse(p)[p[k]] = k (new_of_old from old_of_new, or back).
inline std::vector<std::uint32_t> inverse(const std::vector<std::uint32_t>& permutation) {
  std::vector<std::uint32_t> out(permutation.size());
  for (std::uint32_t k = 0; k < permutation.size(); ++k) out[permutation[k]] = k;
  return out;
}

}  // namespace pebble::state
