#pragma once
// The mean load on one wall over an interval: the force and the torque about a chosen point,
// summed each step (sample) and averaged when read (take). A stamp's pressure or a drive's
// torque fluctuates from step to step with the contacts; its mean over a millisecond is what an
// experiment's load cell reports.
#include <pebble/core/vec3.hpp>
#include <pebble/detail/wall_store.hpp>

#include <cstdint>

namespace pebble {

/// A wall's mean force [N] and torque [N m] over the samples since the last take.
struct wall_load_mean {
  vec3 force = vec3::Zero();
  vec3 torque = vec3::Zero();
  std::uint64_t samples = 0;
};

template <class Kind>
class wall_load_average {
 public:
  /// The load on `wall`, its torque taken about `about` [m].
  explicit wall_load_average(wall_id<Kind> wall, const vec3& about = vec3::Zero())
      : wall_(wall), about_(about) {}

  /// Adds the wall's load of the simulation's last evaluation.
  template <class Simulation>
  void sample(const Simulation& sim) {
    force_ += sim.wall_force(wall_);
    torque_ += sim.wall_torque(wall_, about_);
    ++samples_;
  }
  /// The mean since the last take (zero with no sample), and a fresh start.
  wall_load_mean take() noexcept {
    wall_load_mean mean;
    if (samples_ > 0) {
      const double n = static_cast<double>(samples_);
      mean = {force_ / n, torque_ / n, samples_};
    }
    force_ = torque_ = vec3::Zero();
    samples_ = 0;
    return mean;
  }
  wall_id<Kind> wall() const noexcept { return wall_; }
  const vec3& about() const noexcept { return about_; }

  /// Writes or reads the sums since the last take (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(force_, torque_, samples_);
  }

 private:
  wall_id<Kind> wall_;
  vec3 about_;
  vec3 force_ = vec3::Zero(), torque_ = vec3::Zero();
  std::uint64_t samples_ = 0;
};

}  // namespace pebble
