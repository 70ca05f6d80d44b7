#pragma once
// A CSV time series of the observables (and of the energy ledger when the simulator keeps one),
// one row per call.
#include <pebble/io/text_io.hpp>
#include <pebble/observe/observables.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

namespace pebble::io {

class csv_writer {
 public:
  explicit csv_writer(std::filesystem::path file) : file_(std::move(file)) {}

  template <class Simulation>
  void operator()(const Simulation& sim) {
    if (resume_at_)
      reopen();
    else if (!out_)
      open(Simulation::has_energy_ledger);
    const observables o = observe(sim);
    std::ostream& out = *out_;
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
    check_written(out, file_, "csv_writer");
    written_ = static_cast<std::uint64_t>(out.tellp());
  }

  /// Writes or reads how much of the file was written (checkpoints: core/archive.hpp): a run
  /// resumed from a checkpoint cuts the file there (dropping rows written after it by the run
  /// that was interrupted) and appends.
  template <class Archive>
  void persist(Archive& a) {
    a(written_);
    if constexpr (Archive::loading) resume_at_ = written_ > 0;
  }

 private:
  void reopen() {
    std::filesystem::resize_file(file_, written_);
    out_ = std::make_shared<std::ofstream>(open_output(file_, "csv_writer", 12, std::ios::app));
    resume_at_ = false;
  }

  void open(bool ledger) {
    out_ = std::make_shared<std::ofstream>(open_output(file_, "csv_writer"));
    *out_ << "time,kinetic_translational,kinetic_rotational,momentum_x,momentum_y,momentum_z,"
             "angular_momentum_x,angular_momentum_y,angular_momentum_z,particle_contacts,"
             "wall_contacts,max_overlap";
    if (ledger)
      *out_ << ",gravity_work,wall_work,normal_elastic_work,normal_damping,tangential_work,"
               "rolling_work";
    *out_ << '\n';
  }

  std::filesystem::path file_;
  std::shared_ptr<std::ofstream> out_;  // shared so that the writer stays copyable
  std::uint64_t written_ = 0;           ///< bytes of the file after the last row
  bool resume_at_ = false;              ///< append from written_ at the next row
};

}  // namespace pebble::io
