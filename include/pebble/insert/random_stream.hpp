#pragma once
// Random numbers for scene set-up (sizes, places, orientations), reproducible from a seed on any
// platform: std::mt19937_64's sequence is fixed by the C++ standard, while the standard
// distributions' algorithms are not, so the uniform and normal variates are made here.
#include <cmath>
#include <cstdint>
#include <random>

namespace pebble::insert {

class random_stream {
 public:
  explicit random_stream(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), from the top 53 bits of one draw.
  double uniform() noexcept { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [low, high).
  double uniform(double low, double high) noexcept { return low + (high - low) * uniform(); }
  /// Standard normal (Box-Muller from two uniforms; the first taken in (0, 1]).
  double normal() noexcept {
    const double u = 1.0 - uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2 * 3.14159265358979323846 * v);
  }

  /// Writes or reads the generator's state (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(engine_);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace pebble::insert
