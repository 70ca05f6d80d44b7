#pragma once
// How the bodies' contacts share the bound of a bounded rolling model near rest. Per body b it
// holds s_b = z_b / I_b: z_b the contacts the lists allow the body until their next build (its
// element-pair candidates with other bodies and its wall candidates; a mesh candidate counts as
// many contacts as it can have, mesh_list's slots), I_b its moment of inertia about the rolling
// axis (the bodies' rolling_inverse_inertia, a bound for a clump). The contact pass gives a
// bounded model 2 max(s_i, s_j) for a pair and s_i for a wall contact (rolling/geometry.hpp):
// then a body's bounded torques summed over all its contacts cannot reverse its spin, whatever
// their number (docs/physics/rolling.md states the argument). The lists and bodies are given
// to it after each build.
#include <algorithm>
#include <cstdint>
#include <vector>

namespace pebble::detail {

class rolling_shares {
 public:
  /// Counts the candidates of the lists just built; O(candidates), once per build.
  template <class Bodies, class PairList, class Walls>
  void count(const Bodies& bodies, const PairList& pair_list, const Walls& walls) {
    // z_b is counted into share_ itself (exact in a double) and then scaled by 1/I_b.
    share_.assign(bodies.size(), 0.0);
    for (std::uint32_t ei = 0; ei < pair_list.rows(); ++ei) {
      const std::uint32_t begin = pair_list.row_begin(ei), end = pair_list.row_end(ei);
      if (begin == end) continue;
      share_[bodies.body_of(ei)] += end - begin;
      for (std::uint32_t slot = begin; slot < end; ++slot)
        share_[bodies.body_of(pair_list.neighbor(slot))] += 1.0;
    }
    walls.for_each_set([&](const auto& set) {
      for (const auto& candidates : set.candidates)
        for (std::size_t k = 0; k < candidates.size(); ++k)
          share_[bodies.body_of(candidates.element(k))] += contacts_per_candidate(candidates, k);
    });
    for (std::uint32_t b = 0; b < bodies.size(); ++b)
      share_[b] *= bodies.rolling_inverse_inertia(b);
  }

  /// s_b = z_b / I_b [1/(kg m^2)].
  double operator[](std::uint32_t body) const noexcept { return share_[body]; }

 private:
  template <class Candidates>
  static std::uint32_t contacts_per_candidate(const Candidates& candidates, std::size_t k) {
    if constexpr (requires { Candidates::slot_count; }) {
      const auto triangles = candidates.triangles(k);
      return static_cast<std::uint32_t>(
          std::min<std::size_t>(triangles.last - triangles.first, Candidates::slot_count));
    } else {
      return 1;
    }
  }

  std::vector<double> share_;
};

}  // namespace pebble::detail
