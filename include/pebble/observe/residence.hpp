#pragma once
// Residence and exposure: the time each particle spends in a region (the seed coater's spray
// zone, a mixer's active layer) and how often it enters it. An observer: at each call every
// particle whose centre the region holds is credited with the time since the previous call, so
// wrapped in every(interval, ...) it samples at that interval (the error per visit is at most
// one interval at entry and one at exit). The spread of the times over the particles is the
// coating-uniformity measure of coater studies (coefficient of variation, CoV = sigma / mean).
#include <pebble/core/particle_id.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace pebble {

struct residence_summary {
  std::size_t particles = 0;  ///< present at the last call
  double mean = 0;            ///< mean residence time over them [s]
  double deviation = 0;       ///< their standard deviation [s]
  /// sigma / mean (0 when nobody entered)
  double coefficient_of_variation() const noexcept { return mean > 0 ? deviation / mean : 0; }
};

template <class Region>
class residence_time {
 public:
  explicit residence_time(Region region) : region_(std::move(region)) {
    region_.prepare("residence_time: region");
  }

  template <class Simulation>
  void operator()(const Simulation& sim) {
    const double elapsed = started_ ? sim.time() - last_ : 0;
    started_ = true;
    last_ = sim.time();
    present_.clear();
    for (const particle_id p : sim.particles()) {
      grow(p.index);
      present_.push_back(p.index);
      const bool in = region_.holds(sim.position(p), 0);
      if (in) time_[p.index] += elapsed;
      if (in && !inside_[p.index]) ++visits_[p.index];
      inside_[p.index] = in;
    }
  }

  /// Time particle p has spent in the region so far [s] (0 for one never seen).
  double time_in(particle_id p) const noexcept {
    return p.index < time_.size() ? time_[p.index] : 0.0;
  }
  /// Times p has entered the region (being inside at the first call counts as one entry).
  std::uint32_t visits(particle_id p) const noexcept {
    return p.index < visits_.size() ? visits_[p.index] : 0u;
  }
  /// Writes or reads every particle's time and visits so far (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(time_, visits_, inside_, present_, last_, started_);
    a.require(visits_.size() == time_.size() && inside_.size() == time_.size(),
              "a residence time's records differ in length");
    for (const std::uint32_t p : present_)
      a.require(p < time_.size(), "a residence time names a particle it has no record of");
  }

  /// Mean and spread over the particles present at the last call.
  residence_summary summary() const noexcept {
    residence_summary s;
    s.particles = present_.size();
    if (present_.empty()) return s;
    double sum = 0, squares = 0;
    for (const std::uint32_t p : present_) {
      sum += time_[p];
      squares += time_[p] * time_[p];
    }
    const double n = static_cast<double>(present_.size());
    s.mean = sum / n;
    s.deviation = std::sqrt(std::max(0.0, squares / n - s.mean * s.mean));
    return s;
  }

 private:
  void grow(std::uint32_t index) {
    if (index < time_.size()) return;
    time_.resize(index + 1, 0.0);
    visits_.resize(index + 1, 0);
    inside_.resize(index + 1, false);
  }

  Region region_;
  std::vector<double> time_;
  std::vector<std::uint32_t> visits_;
  std::vector<bool> inside_;
  std::vector<std::uint32_t> present_;
  double last_ = 0;
  bool started_ = false;
};

}  // namespace pebble
