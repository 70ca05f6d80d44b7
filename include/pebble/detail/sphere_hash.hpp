#pragma once
// Sphere centres and radii hashed by cubic cell, for asking whether a sphere or a point overlaps
// any stored sphere: the free-space test of the random fill (insert/fill.hpp) and the point
// sampling of the solid fraction (observe/solid_fraction.hpp). Outside the step loop only.
#include <pebble/core/vec3.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace pebble::detail {

class sphere_hash {
 public:
  explicit sphere_hash(double cell) : cell_(cell) {}
  void add(const vec3& x, double r) {
    centres_.push_back(x);
    radii_.push_back(r);
    cells_[key(x)].push_back(static_cast<std::uint32_t>(centres_.size() - 1));
  }
  /// Whether a sphere of radius r at x overlaps any stored one (all radii <= cell / 2).
  bool overlaps(const vec3& x, double r) const {
    const auto c = cell_of(x);
    for (std::int64_t i = c[0] - 1; i <= c[0] + 1; ++i)
      for (std::int64_t j = c[1] - 1; j <= c[1] + 1; ++j)
        for (std::int64_t k = c[2] - 1; k <= c[2] + 1; ++k) {
          const auto it = cells_.find(pack(i, j, k));
          if (it == cells_.end()) continue;
          for (const std::uint32_t s : it->second) {
            const double reach = r + radii_[s];
            if ((centres_[s] - x).squaredNorm() < reach * reach) return true;
          }
        }
    return false;
  }

 private:
  std::array<std::int64_t, 3> cell_of(const vec3& x) const noexcept {
    return {static_cast<std::int64_t>(std::floor(x.x() / cell_)),
            static_cast<std::int64_t>(std::floor(x.y() / cell_)),
            static_cast<std::int64_t>(std::floor(x.z() / cell_))};
  }
  static std::uint64_t pack(std::int64_t i, std::int64_t j, std::int64_t k) noexcept {
    const auto field = [](std::int64_t v) {
      return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1fffff;
    };
    return field(i) << 42 | field(j) << 21 | field(k);
  }
  std::uint64_t key(const vec3& x) const noexcept {
    const auto c = cell_of(x);
    return pack(c[0], c[1], c[2]);
  }

  double cell_;
  std::vector<vec3> centres_;
  std::vector<double> radii_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

}  // namespace pebble::detail
