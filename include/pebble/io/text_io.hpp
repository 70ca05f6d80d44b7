#pragma once
// What every file pebble writes or reads shares: streams in the classic "C" locale whatever the
// program's global locale (a German locale would otherwise write 0,001 and break CSV, VTK and
// clump files), writes checked so that a full disk or a file-size limit is an error naming the
// file instead of a silently cut file, and numbers parsed with std::from_chars (locale-free,
// exact for the shortest round-trip text, subnormals included).
#include <pebble/core/error.hpp>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <locale>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace pebble::io {

/// Opens `file` for writing (its directory created; `mode` std::ios::app appends), in the
/// classic locale with `precision` significant digits; throws std::runtime_error naming `what`
/// and the file if it cannot.
inline std::ofstream open_output(const std::filesystem::path& file, std::string_view what,
                                 int precision = 12,
                                 std::ios::openmode mode = std::ios::out | std::ios::trunc) {
  if (!file.parent_path().empty()) std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, mode);
  if (!out)
    throw std::runtime_error(pebble::detail::concat(what, ": cannot write ", file.string()));
  out.imbue(std::locale::classic());
  out.precision(precision);
  return out;
}

/// Flushes `out` and throws std::runtime_error naming `what` and the file if any write to it
/// failed (a full disk, a file-size limit, a closed pipe).
inline void check_written(std::ostream& out, const std::filesystem::path& file,
                          std::string_view what) {
  out.flush();
  if (!out)
    throw std::runtime_error(pebble::detail::concat(what, ": writing ", file.string(),
                                                    " failed (disk full or file-size limit?)"));
}

/// The finite number `text` spells in full (C locale; a leading '+' allowed, no spaces), or
/// false.
inline bool parse_number(std::string_view text, double& value) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  const std::from_chars_result r = std::from_chars(text.data(), end, value);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(value);
}

}  // namespace pebble::io
