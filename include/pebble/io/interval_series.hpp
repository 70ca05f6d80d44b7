#pragma once
// The shared part of the CSV series observers (io/wall_load_writer.hpp,
// io/triangle_load_writer.hpp): the file, opened with its header at the first call, and the
// clock that says when an interval has ended (interval 0: at every call).
#include <pebble/core/error.hpp>
#include <pebble/io/text_io.hpp>

#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pebble::io {

class interval_series {
 public:
  /// `what` names the observer in errors; interval [s] >= 0.
  interval_series(std::filesystem::path file, double interval, std::string_view what)
      : file_(std::move(file)), interval_(interval), what_(what) {
    pebble::detail::require_non_negative(pebble::detail::concat(what_, ": interval"), interval);
  }

  bool started() const noexcept { return out_ != nullptr; }
  /// Opens the file with its header line; the first interval starts at `now`.
  void start(double now, std::string_view header) {
    out_ = std::make_shared<std::ofstream>(open_output(file_, what_));
    *out_ << header << '\n';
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
  std::ostream& out() noexcept { return *out_; }
  /// A row is complete: flushed, and a failed write reported naming the file.
  void written() { check_written(*out_, file_, what_); }

 private:
  std::filesystem::path file_;
  double interval_;
  std::string what_;
  double next_ = 0;
  std::shared_ptr<std::ofstream> out_;  // shared so that the observer stays copyable
};

}  // namespace pebble::io
