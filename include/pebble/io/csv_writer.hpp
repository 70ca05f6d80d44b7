#pragma once
// A CSV time series of the observables (and of the energy ledger when the simulator keeps one),
// one row per call, at most one per step (observe/once_per_step.hpp); continued by a run
// resumed from a checkpoint (io/csv_output.hpp).
#include <pebble/io/csv_output.hpp>
#include <pebble/observe/observables.hpp>
#include <pebble/observe/once_per_step.hpp>

#include <filesystem>
#include <string_view>

namespace pebble::io {

class csv_writer {
 public:
  explicit csv_writer(std::filesystem::path file) : file_(std::move(file), "csv_writer") {}

  template <class Simulation>
  void operator()(const Simulation& sim) {
    if (!once_.first(sim.steps())) return;
    const observables o = observe(sim);
    std::ostream& out = file_.out(header(Simulation::has_energy_ledger));
    out << o.time << ',' << o.kinetic_translational << ',' << o.kinetic_rotational;
    for (int k = 0; k < 3; ++k) out << ',' << o.linear_momentum[k];
    for (int k = 0; k < 3; ++k) out << ',' << o.angular_momentum[k];
    out << ',' << o.particle_contacts << ',' << o.wall_contacts << ',' << o.max_overlap;
    if constexpr (Simulation::has_energy_ledger) {
      const auto& l = sim.ledger();
      out << ',' << l.gravity_work << ',' << l.wall_work << ',' << l.normal_elastic_work << ','
          << l.normal_damping << ',' << l.tangential_work << ',' << l.rolling_work;
    }
    out << '\n';
    file_.row_written();
  }

  /// Writes or reads how much of the file was written (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(file_, once_);
  }

 private:
  static std::string_view header(bool ledger) noexcept {
    constexpr std::string_view with_ledger =
        "time,kinetic_translational,kinetic_rotational,momentum_x,momentum_y,momentum_z,"
        "angular_momentum_x,angular_momentum_y,angular_momentum_z,particle_contacts,"
        "wall_contacts,max_overlap,gravity_work,wall_work,normal_elastic_work,normal_damping,"
        "tangential_work,rolling_work";
    constexpr std::string_view without = with_ledger.substr(0, with_ledger.find(",gravity_work"));
    return ledger ? with_ledger : without;
  }

  csv_output file_;
  once_per_step once_;
};

}  // namespace pebble::io
