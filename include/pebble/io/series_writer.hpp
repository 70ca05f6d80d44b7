#pragma once
// A CSV time series of any measurements: named columns, each a function of the simulation,
// written one row per call after the time (wrap in every() for a sampling interval). For the
// quantities that are one number per state: a packing fraction, a void ratio, a heap's angle,
// a wall's load, the particles removed so far.
#include <pebble/core/error.hpp>
#include <pebble/io/text_io.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <stdexcept>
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
      : file_(std::move(file)), columns_(std::move(columns)) {
    if (columns_.empty())
      throw invalid_parameter("series_writer: no columns; allowed range [1, inf)");
    for (std::size_t k = 0; k < columns_.size(); ++k)
      if (columns_[k].name.empty() || !columns_[k].value)
        throw invalid_parameter(pebble::detail::concat(
            "series_writer: column #", k, " has no name or no function; both are needed"));
  }

  void operator()(const Simulation& sim) {
    if (!out_) open();
    std::ostream& out = *out_;
    out << sim.time();
    for (const column& c : columns_) out << ',' << c.value(sim);
    out << '\n';
    check_written(out, file_, "series_writer");
  }

 private:
  void open() {
    out_ = std::make_shared<std::ofstream>(open_output(file_, "series_writer"));
    *out_ << "time";
    for (const column& c : columns_) *out_ << ',' << c.name;
    *out_ << '\n';
  }

  std::filesystem::path file_;
  std::vector<column> columns_;
  std::shared_ptr<std::ofstream> out_;  // shared so that the writer stays copyable
};

}  // namespace pebble::io
