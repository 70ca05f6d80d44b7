#pragma once
// A CSV file written a row at a time, for the series observers (io/csv_writer.hpp,
// io/series_writer.hpp, io/interval_series.hpp): created with its header at the first row,
// every row flushed and checked (io/text_io.hpp), and continued by a run resumed from a
// checkpoint. The file's length after its last complete row is part of the checkpoint; the
// first row after a resume cuts the file back to that length (dropping what the interrupted
// run wrote after the checkpoint) and appends.
#include <pebble/core/error.hpp>
#include <pebble/io/text_io.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace pebble::io {

class csv_output {
 public:
  /// `what` names the observer in errors.
  csv_output(std::filesystem::path file, std::string_view what)
      : file_(std::move(file)), what_(what) {}

  /// The stream to write the next row to: the file is created with `header` as its first line
  /// at the first call, and cut back and reopened at the first after a resume.
  std::ostream& out(std::string_view header) {
    if (resuming_)
      reopen();
    else if (!stream_)
      open(header);
    return *stream_;
  }
  /// The row is complete: flushed, and a failed write reported naming the file.
  void row_written() {
    check_written(*stream_, file_, what_);
    written_ = static_cast<std::uint64_t>(stream_->tellp());
  }
  const std::filesystem::path& file() const noexcept { return file_; }

  /// Writes or reads the file's length after its last complete row (core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(written_);
    if constexpr (Archive::loading) {
      stream_.reset();
      resuming_ = written_ > 0;
    }
  }

 private:
  void open(std::string_view header) {
    stream_ = std::make_shared<std::ofstream>(open_output(file_, what_));
    *stream_ << header << '\n';
    row_written();
  }
  void reopen() {
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(file_, error);
    if (error || size < written_)
      throw std::runtime_error(pebble::detail::concat(
          what_, ": cannot continue ", file_.string(), ": the checkpoint's run wrote ", written_,
          " bytes of it, the file has ", error ? std::uintmax_t{0} : size));
    std::filesystem::resize_file(file_, written_);
    stream_ = std::make_shared<std::ofstream>(open_output(file_, what_, 12, std::ios::app));
    resuming_ = false;
  }

  std::filesystem::path file_;
  std::string what_;
  std::shared_ptr<std::ofstream> stream_;  // shared so that the observer stays copyable
  std::uint64_t written_ = 0;              ///< the file's length after the last complete row
  bool resuming_ = false;                  ///< cut back to written_ and append at the next row
};

}  // namespace pebble::io
