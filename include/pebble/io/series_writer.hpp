#pragma once
// A CSV time series of any measurements: named columns, each a function of the simulation,
// written one row per call (at most one per step: observe/once_per_step.hpp) after the time
// (wrap in every() for a sampling interval). For the quantities that are one number per state:
// a packing fraction, a void ratio, a heap's angle, a wall's load, the particles removed so
// far. Continued by a run resumed from a checkpoint (io/csv_output.hpp).
#include <pebble/core/error.hpp>
#include <pebble/io/csv_output.hpp>
#include <pebble/observe/once_per_step.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace pebble::io {

template <class Simulation>
class series_writer {
 public:
  struct column {
    std::string name;
    std::function<double(const Simulation&)> value;
  };

  series_writer(std::filesystem::path file, std::vector<column> columns)
      : file_(std::move(file), "series_writer"), columns_(std::move(columns)) {
    if (columns_.empty())
      throw invalid_parameter("series_writer: no columns; allowed range [1, inf)");
    for (std::size_t k = 0; k < columns_.size(); ++k)
      if (columns_[k].name.empty() || !columns_[k].value)
        throw invalid_parameter(pebble::detail::concat(
            "series_writer: column #", k, " has no name or no function; both are needed"));
    for (const column& c : columns_) header_ += "," + c.name;
  }

  void operator()(const Simulation& sim) {
    if (!once_.first(sim.steps())) return;
    std::ostream& out = file_.out(header_);
    out << sim.time();
    for (const column& c : columns_) out << ',' << c.value(sim);
    out << '\n';
    file_.row_written();
  }

  /// Writes or reads how much of the file was written (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(file_, once_);
  }

 private:
  csv_output file_;
  std::vector<column> columns_;
  std::string header_ = "time";
  once_per_step once_;
};

}  // namespace pebble::io
