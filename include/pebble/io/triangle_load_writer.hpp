#pragma once
// A CSV time series of the loads on a mesh wall's triangles: an observer for simulation::run that
// sums each triangle's force after every step and writes, at the end of each interval, one row
// per loaded triangle with its mean force and the mean normal stress on it (the force along the
// triangle's normal over its area, positive when pressed; interval 0: every step). Columns:
// time, triangle, force_x, force_y, force_z, normal_stress, samples.
#include <pebble/detail/wall_store.hpp>
#include <pebble/io/interval_series.hpp>
#include <pebble/wall/mesh.hpp>
#include <pebble/observe/once_per_step.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace pebble::io {

class triangle_load_writer {
 public:
  /// Writes `file`; `interval` [s] >= 0.
  triangle_load_writer(std::filesystem::path file, wall_id<wall::mesh> wall, double interval)
      : series_(std::move(file), interval, "triangle_load_writer"), wall_(wall) {}

  /// The first call opens the file and marks the start; each later one samples the triangles'
  /// loads of the last evaluation.
  template <class Simulation>
  void operator()(const Simulation& sim) {
    if (!once_.first(sim.steps())) return;
    if (!series_.started()) {
      series_.start(sim.time(), "time,triangle,force_x,force_y,force_z,normal_stress,samples");
      return;
    }
    const std::vector<vec3> forces = sim.wall_triangle_forces(wall_);
    sum_.resize(forces.size(), vec3::Zero());
    for (std::size_t t = 0; t < forces.size(); ++t) sum_[t] += forces[t];
    ++samples_;
    if (!series_.ended(sim.time(), sim.time_step())) return;
    const wall::mesh& mesh = sim.wall(wall_);
    const double n = static_cast<double>(samples_);
    std::ostream& out = series_.out();
    for (std::size_t t = 0; t < sum_.size(); ++t) {
      if (sum_[t] == vec3::Zero()) continue;
      const vec3 mean = sum_[t] / n;
      const vec3 normal = mesh.rotation * mesh.geometry->normal(t);
      // Touched from either face, a triangle is pressed by the normal part of its force.
      const double pressure = std::abs(mean.dot(normal)) / mesh.geometry->area(t);
      out << sim.time() << ',' << t << ',' << mean.x() << ',' << mean.y() << ',' << mean.z() << ','
          << pressure << ',' << samples_ << '\n';
    }
    series_.written();
    std::fill(sum_.begin(), sum_.end(), vec3::Zero());
    samples_ = 0;
  }

  /// Writes or reads the file's progress and the interval's sums (checkpoints:
  /// core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(series_, sum_, samples_, once_);
  }

 private:
  interval_series series_;
  once_per_step once_;
  wall_id<wall::mesh> wall_;
  std::vector<vec3> sum_;
  std::uint64_t samples_ = 0;
};

}  // namespace pebble::io
