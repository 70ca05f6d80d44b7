#pragma once
// Batches over arrays of small fixed-size records of doubles (3-vectors, quaternions), for the
// body passes in lanes (state/sphere_lanes.hpp, state/clump_lanes.hpp; core/lanes.hpp).
//
// `width` consecutive records of N doubles are N x width consecutive doubles, read as N batches
// ("packed"): a component-wise update needs no transposition. A per-body scalar is spread over
// the N batches by a fixed permutation, and a constant record's components lie in a fixed
// pattern. Where the arithmetic needs one record per lane (a norm, a rotation), component<K>
// takes component K of every record into one batch by fixed shuffles.
#include <pebble/core/lanes.hpp>
#include <pebble/core/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pebble::state {

#if PEBBLE_HAS_LANES
namespace packed_lanes {

using batch = lane::batch;
inline constexpr std::size_t width = batch::size;
static_assert(sizeof(vec3) == 3 * sizeof(double), "vec3 arrays must be packed triples");

/// The N batches of `width` consecutive records of N doubles.
template <std::size_t N>
struct packed_records {
  batch c[N];

  static packed_records load(const double* p) noexcept {
    packed_records out;
    for (std::size_t k = 0; k < N; ++k) out.c[k] = batch::load_unaligned(p + k * width);
    return out;
  }
  void store(double* p) const noexcept {
    for (std::size_t k = 0; k < N; ++k) c[k].store_unaligned(p + k * width);
  }
};

/// The three batches of `width` 3-vectors.
struct packed : packed_records<3> {
  static packed load(const std::vector<vec3>& a, std::uint32_t i) noexcept {
    return {packed_records<3>::load(a[i].data())};
  }
  void store(std::vector<vec3>& a, std::uint32_t i) const noexcept {
    packed_records<3>::store(a[i].data());
  }
};

/// Lane l of the K-th batch of `width` packed records of N holds a component of record
/// (K width + l) / N.
template <std::size_t K, std::size_t N>
struct owner_of_lane {
  static constexpr std::uint64_t get(std::size_t l, std::size_t n) { return (K * n + l) / N; }
};
template <std::size_t K, std::size_t N = 3>
inline batch spread(const batch& per_body) noexcept {
  return xsimd::swizzle(
      per_body, xsimd::make_batch_constant<xsimd::batch<std::uint64_t>, owner_of_lane<K, N>>());
}

/// Component K of record l lies at packed place N l + K, in batch (N l + K) / width at lane
/// (N l + K) % width.
template <std::size_t K, std::size_t S, std::size_t N>
struct taken_from {
  static constexpr std::uint64_t get(std::size_t l, std::size_t n) {
    return (N * l + K) / n == S ? (N * l + K) % n : 0;
  }
};
template <std::size_t K, std::size_t S, std::size_t N>
struct lies_in {
  static constexpr bool get(std::size_t l, std::size_t n) { return (N * l + K) / n == S; }
};
/// Component K of the records from batch S on, one record per lane.
template <std::size_t K, std::size_t N, std::size_t S = 0>
inline batch component_from(const packed_records<N>& p) noexcept {
  const batch taken = xsimd::swizzle(
      p.c[S], xsimd::make_batch_constant<xsimd::batch<std::uint64_t>, taken_from<K, S, N>>());
  if constexpr (S + 1 == N)
    return taken;
  else
    return xsimd::select(xsimd::make_batch_bool_constant<batch, lies_in<K, S, N>>(), taken,
                         component_from<K, N, S + 1>(p));
}
template <std::size_t K, std::size_t N>
inline batch component(const packed_records<N>& p) noexcept {
  return component_from<K, N>(p);
}

/// The three components of `width` packed 3-vectors, one vector per lane.
inline lane_vec3<batch> vectors(const packed_records<3>& p) noexcept {
  return {{component<0>(p), component<1>(p), component<2>(p)}};
}

/// A per-body scalar spread over the three batches of its bodies' vectors.
inline packed spread_scalars(const std::vector<double>& a, std::uint32_t i) noexcept {
  const batch per_body = batch::load_unaligned(&a[i]);
  return {{{spread<0>(per_body), spread<1>(per_body), spread<2>(per_body)}}};
}

/// A vector's components in the pattern of the packed batches.
inline packed repeated(const vec3& v) noexcept {
  alignas(64) double pattern[3 * width];
  for (std::size_t k = 0; k < 3 * width; ++k) pattern[k] = v[static_cast<Eigen::Index>(k % 3)];
  return {packed_records<3>::load(pattern)};
}

}  // namespace packed_lanes
#endif

}  // namespace pebble::state
