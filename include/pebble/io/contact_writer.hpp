#pragma once
// Contact snapshots: one CSV file per call (at most one per step), <prefix>_NNNNNN.csv, one row per touching contact at
// the current state: the particles (j = -1 for a wall), the contact point, the unit normal
// (from j, or the wall, towards i), the overlap, the normal force (its magnitude along the
// normal, positive in compression; a cohesionless law's damping can make it briefly negative)
// and the tangential force vector on i (simulation::for_each_contact).
#include <pebble/core/archive.hpp>
#include <pebble/io/numbered_files.hpp>
#include <pebble/observe/once_per_step.hpp>

#include <filesystem>
#include <memory>

namespace pebble::io {

class contact_writer {
 public:
  explicit contact_writer(std::filesystem::path prefix)
      : files_(std::make_shared<numbered_files>(std::move(prefix), "contact_writer")) {}

  template <class Simulation>
  void operator()(const Simulation& sim) {
    if (!once_.first(sim.steps())) return;
    std::ofstream out = files_->open_next(".csv");
    out << "time,i,j,x,y,z,nx,ny,nz,overlap,normal_force,ft_x,ft_y,ft_z\n";
    sim.for_each_contact([&](const auto& c) {
      out << sim.time() << ',' << c.particle_i.index << ',';
      if (c.on_wall())
        out << -1;
      else
        out << c.particle_j.index;
      out << ',' << c.point.x() << ',' << c.point.y() << ',' << c.point.z() << ',' << c.normal.x()
          << ',' << c.normal.y() << ',' << c.normal.z() << ',' << c.overlap << ',' << c.normal_force
          << ',' << c.tangential_force.x() << ',' << c.tangential_force.y() << ','
          << c.tangential_force.z() << '\n';
    });
    files_->written(out);
  }

  std::size_t files() const noexcept { return files_->count(); }

  /// Writes or reads how many files were written (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    pebble::detail::persist_shared(a, files_);
    a(once_);
  }

 private:
  std::shared_ptr<numbered_files> files_;  // shared so that the writer stays copyable
  once_per_step once_;
};

}  // namespace pebble::io
