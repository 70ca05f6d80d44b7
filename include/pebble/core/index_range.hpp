#pragma once
// A half-open range of indices (bodies, elements, list rows) and its even split into parts, the
// unit of work the threads of a simulation share.
#include <cstdint>

namespace pebble {

struct index_range {
  std::uint32_t first = 0, last = 0;
};

/// Part `part` of `parts` near-equal consecutive pieces of [0, count).
constexpr index_range share_of(std::uint32_t count, unsigned parts, unsigned part) noexcept {
  const auto cut = [&](unsigned p) {
    return static_cast<std::uint32_t>(static_cast<std::uint64_t>(count) * p / parts);
  };
  return {cut(part), cut(part + 1)};
}

}  // namespace pebble
