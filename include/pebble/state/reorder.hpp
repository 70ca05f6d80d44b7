#pragma once
// Re-storing per-body arrays in a new order (the spatial sort of the bodies), and the
// permutations that describe it.
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace pebble::state {

/// The new index of an entry that a re-storing dropped.
inline constexpr std::uint32_t dropped = 0xffffffffu;

/// Each array's entry k becomes its old entry old_of_new[k] (old_of_new may leave entries out:
/// they are dropped).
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

/// The inverse of a re-storing of `size` entries: inverse(p)[p[k]] = k (new_of_old from
/// old_of_new), `dropped` for the entries p leaves out. For a permutation, size is its own.
inline std::vector<std::uint32_t> inverse(const std::vector<std::uint32_t>& old_of_new,
                                          std::size_t size) {
  std::vector<std::uint32_t> out(size, dropped);
  for (std::uint32_t k = 0; k < old_of_new.size(); ++k) out[old_of_new[k]] = k;
  return out;
}
inline std::vector<std::uint32_t> inverse(const std::vector<std::uint32_t>& permutation) {
  return inverse(permutation, permutation.size());
}

}  // namespace pebble::state
