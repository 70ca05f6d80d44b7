#pragma once
// Per-particle CSV snapshots: one file per call (at most one per step), <prefix>_NNNNNN.csv, one row per particle
// present (by number): id, material, mass, position, velocity, angular velocity, and the shape:
// the radius of a sphere; the clump type's index, name and orientation of a clump (the axis of
// an axisymmetric one, the quaternion w, x, y, z of a general one). Columns are named in the
// first line; time and step are in every row so that the files concatenate into one table.
#include <pebble/core/archive.hpp>
#include <pebble/core/particle_id.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/io/numbered_files.hpp>
#include <pebble/observe/once_per_step.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <type_traits>

namespace pebble::io {

class particle_writer {
 public:
  explicit particle_writer(std::filesystem::path prefix)
      : files_(std::make_shared<numbered_files>(std::move(prefix), "particle_writer")) {}

  template <class Simulation>
  void operator()(const Simulation& sim) {
    if (!once_.first(sim.steps())) return;
    std::ofstream out = files_->open_next(".csv");
    out << "time,step,id,material,mass,x,y,z,vx,vy,vz,wx,wy,wz";
    if constexpr (!Simulation::has_orientation)
      out << ",radius\n";
    else if constexpr (std::is_same_v<typename Simulation::orientation_type, vec3>)
      out << ",type,type_name,axis_x,axis_y,axis_z\n";
    else
      out << ",type,type_name,q_w,q_x,q_y,q_z\n";
    const auto& b = sim.bodies();
    for (const particle_id p : sim.particles()) {
      const vec3 &x = sim.position(p), &v = sim.velocity(p), w = sim.angular_velocity(p);
      out << sim.time() << ',' << sim.steps() << ',' << p.index << ',' << sim.material_of(p).index
          << ',' << sim.mass(p) << ',' << x.x() << ',' << x.y() << ',' << x.z() << ',' << v.x()
          << ',' << v.y() << ',' << v.z() << ',' << w.x() << ',' << w.y() << ',' << w.z();
      if constexpr (!Simulation::has_orientation) {
        out << ',' << sim.radius(p) << '\n';
      } else {
        const std::uint32_t type = b.classes[b.body_class[sim.slot_of(p)]].type;
        out << ',' << type << ",\"" << b.types[type].shape.type_name() << '"';
        const auto& o = sim.orientation(p);
        if constexpr (std::is_same_v<typename Simulation::orientation_type, vec3>)
          out << ',' << o.x() << ',' << o.y() << ',' << o.z() << '\n';
        else
          out << ',' << o.w() << ',' << o.x() << ',' << o.y() << ',' << o.z() << '\n';
      }
    }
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
