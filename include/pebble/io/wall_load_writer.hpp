#pragma once
// A CSV time series of one wall's load: an observer for simulation::run that samples the wall
// after every step and writes, at the end of each interval, a row with the mean force and the
// mean torque about a chosen point over it (interval 0: a row per step, the raw loads).
// Columns: time, force_x, force_y, force_z, torque_x, torque_y, torque_z, samples.
#include <pebble/core/error.hpp>
#include <pebble/io/interval_series.hpp>
#include <pebble/observe/wall_load_average.hpp>
#include <pebble/observe/once_per_step.hpp>

#include <filesystem>

namespace pebble::io {

template <class Kind>
class wall_load_writer {
 public:
  /// Writes `file`; `interval` [s] >= 0; torques about `about` [m].
  wall_load_writer(std::filesystem::path file, wall_id<Kind> wall, double interval,
                   const vec3& about = vec3::Zero())
      : series_(std::move(file), interval, "wall_load_writer"), average_(wall, about) {
    pebble::detail::require_finite_vector("wall_load_writer: about", about);
  }

  /// The first call opens the file and marks the start (run's call before its first step);
  /// each later one samples the wall's last load.
  template <class Simulation>
  void operator()(const Simulation& sim) {
    if (!once_.first(sim.steps())) return;
    if (!series_.started()) {
      series_.start(sim.time(), "time,force_x,force_y,force_z,torque_x,torque_y,torque_z,samples");
      return;
    }
    average_.sample(sim);
    if (!series_.ended(sim.time(), sim.time_step())) return;
    const wall_load_mean mean = average_.take();
    std::ostream& out = series_.out();
    out << sim.time();
    for (int k = 0; k < 3; ++k) out << ',' << mean.force[k];
    for (int k = 0; k < 3; ++k) out << ',' << mean.torque[k];
    out << ',' << mean.samples << '\n';
    series_.written();
  }

  /// Writes or reads the file's progress and the interval's sums (checkpoints:
  /// core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(series_, average_, once_);
  }

 private:
  interval_series series_;
  once_per_step once_;
  wall_load_average<Kind> average_;
};

}  // namespace pebble::io
