#pragma once
// The shared part of the CSV series observers that average over intervals
// (io/wall_load_writer.hpp, io/triangle_load_writer.hpp): the file (io/csv_output.hpp), opened
// with its header at the first call, and the clock that says when an interval has ended
// (interval 0: at every call).
#include <pebble/core/error.hpp>
#include <pebble/io/csv_output.hpp>

#include <filesystem>
#include <string_view>

namespace pebble::io {

class interval_series {
 public:
  /// `what` names the observer in errors; interval [s] >= 0.
  interval_series(std::filesystem::path file, double interval, std::string_view what)
      : file_(std::move(file), what), interval_(interval) {
    pebble::detail::require_non_negative(pebble::detail::concat(what, ": interval"), interval);
  }

  bool started() const noexcept { return started_; }
  /// Opens the file with its header line; the first interval starts at `now`.
  void start(double now, std::string_view header) {
    file_.out(header);
    started_ = true;
    next_ = now + interval_;
  }
  /// Whether the interval has ended at `now` (a part in 1e6 of a step of slack: steps rarely
  /// land on its end); if so the next one starts.
  bool ended(double now, double time_step) noexcept {
    const double slack = 1e-6 * time_step;
    if (now + slack < next_) return false;
    if (interval_ > 0)
      while (next_ <= now + slack) next_ += interval_;
    return true;
  }
  /// The stream for the rows of an ended interval (once started).
  std::ostream& out() { return file_.out({}); }
  /// The rows are complete: flushed, and a failed write reported naming the file.
  void written() { file_.row_written(); }

  /// Writes or reads the file's progress and the clock (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(file_, next_, started_);
  }

 private:
  csv_output file_;
  double interval_;
  double next_ = 0;
  bool started_ = false;
};

}  // namespace pebble::io
