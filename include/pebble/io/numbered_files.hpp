#pragma once
// Snapshot series: one file per call, <prefix>_NNNNNN<extension>, numbered from 0, the directory
// created at the first (io/vtk_writer.hpp, io/particle_writer.hpp, io/contact_writer.hpp).
#include <pebble/core/error.hpp>
#include <pebble/io/text_io.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pebble::io {

class numbered_files {
 public:
  /// `what` names the writer in errors.
  numbered_files(std::filesystem::path prefix, std::string_view what)
      : prefix_(std::move(prefix)), what_(what) {
    if (prefix_.filename().empty())
      throw invalid_parameter(
          pebble::detail::concat(what_, ": prefix '", prefix_.string(), "' has no file name part"));
  }

  /// The path of file `index` with `extension` (".csv"), optionally with a part name between
  /// the prefix and the number (<prefix>_<part>_NNNNNN).
  std::filesystem::path path(std::size_t index, std::string_view extension,
                             std::string_view part = {}) const {
    char number[32];
    std::snprintf(number, sizeof number, "_%06zu", index);
    std::string name = prefix_.string();
    if (!part.empty()) name.append("_").append(part);
    return name + number + std::string(extension);
  }

  /// Opens the next file of the series for writing (12 significant digits, classic locale);
  /// the writer calls written() when it is complete.
  std::ofstream open_next(std::string_view extension) {
    last_ = path(count_++, extension);
    return open_output(last_, what_);
  }
  /// The file last opened is complete: flushed, and a failed write reported naming it.
  void written(std::ostream& out) const { check_written(out, last_, what_); }
  /// Files opened so far.
  std::size_t count() const noexcept { return count_; }
  const std::filesystem::path& prefix() const noexcept { return prefix_; }

  /// Writes or reads how many files were opened (checkpoints: core/archive.hpp): a resumed
  /// run numbers its files on.
  template <class Archive>
  void persist(Archive& a) {
    a(count_);
  }

 private:
  std::filesystem::path prefix_, last_;
  std::string what_;
  std::size_t count_ = 0;
};

}  // namespace pebble::io
