#pragma once
// Checkpoint files: the whole state of a simulation (simulation::persist) and of the observers
// given beside it, so that a run of hours survives an interruption and continues bit for bit.
//
//   io::save_checkpoint(sim, "run/state.pebble", inlet, sink);   // between steps
//   io::load_checkpoint(sim, "run/state.pebble", inlet, sink);   // a simulation set up alike
//
// The file (docs/checkpoints.md): the magic "PEBBLECK", the format version, the bundle's
// description (simulation::bundle_description), the payload's length and its FNV-1a 64-bit
// checksum, then the payload: the simulation's state, the number of observers' states and each
// as a length and its bytes. A file of another format version, of another bundle, truncated or
// corrupted is refused with invalid_parameter naming the file and the difference; nothing is
// changed unless the whole file reads. Writing goes to "<file>.partial", flushed to the disk,
// then renamed over the file: a crash during a write leaves the previous checkpoint whole.
#include <pebble/core/archive.hpp>
#include <pebble/core/error.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>
#if __has_include(<unistd.h>)
#include <unistd.h>
#endif

namespace pebble::io {

/// The version of the checkpoint format this build writes and the only one it reads. It
/// changes whenever the state of any part of the simulator changes its layout.
inline constexpr std::uint32_t checkpoint_format = 2;

namespace checkpoint_detail {

inline constexpr std::string_view magic = "PEBBLECK";

inline std::uint64_t checksum(std::string_view bytes) noexcept {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

template <class T>
void append(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

/// The field of `description` ("a=x;b=y") that differs from `other`'s, as "a=x" and "a=y".
inline std::pair<std::string, std::string> first_difference(std::string_view description,
                                                            std::string_view other) {
  auto split = [](std::string_view d) {
    std::vector<std::string_view> fields;
    for (std::size_t start = 0; start <= d.size();) {
      const std::size_t end = std::min(d.find(';', start), d.size());
      fields.push_back(d.substr(start, end - start));
      start = end + 1;
    }
    return fields;
  };
  const auto a = split(description), b = split(other);
  for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
    const std::string_view x = k < a.size() ? a[k] : "(nothing)";
    const std::string_view y = k < b.size() ? b[k] : "(nothing)";
    if (x != y) return {std::string(x), std::string(y)};
  }
  return {std::string(description), std::string(other)};
}

/// Writes `bytes` to `file` through "<file>.partial", flushed to the disk and renamed.
inline void write_atomically(const std::filesystem::path& file, const std::string& bytes) {
  if (!file.parent_path().empty()) std::filesystem::create_directories(file.parent_path());
  std::filesystem::path partial = file;
  partial += ".partial";
  std::FILE* out = std::fopen(partial.c_str(), "wb");
  if (!out)
    throw std::runtime_error(pebble::detail::concat("checkpoint: cannot write ", partial.string()));
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), out) == bytes.size();
  ok = std::fflush(out) == 0 && ok;
#if __has_include(<unistd.h>)
  ok = ::fsync(::fileno(out)) == 0 && ok;
#endif
  ok = std::fclose(out) == 0 && ok;
  if (!ok) {
    std::filesystem::remove(partial);
    throw std::runtime_error(pebble::detail::concat("checkpoint: writing ", partial.string(),
                                                    " failed (disk full or file-size limit?)"));
  }
  std::filesystem::rename(partial, file);
}

/// Whether an observer lists its state for a checkpoint. Every observer given to one must: a
/// closure or struct without a persist member would be copied as its bytes, pointers and
/// references included, which mean nothing in the process that reads the file. A function
/// that holds no state goes in as every(interval, f), whose persist holds its schedule.
template <class Observer>
inline constexpr bool persists = pebble::detail::self_persisting<Observer,
                                                                 pebble::detail::archive_writer>;

}  // namespace checkpoint_detail

/// Writes the state of `sim` and of each observer in `observers` (each with a persist member:
/// insert::stream, sink, at, every, checkpoints, ...) to `file`, between steps. Throws
/// std::runtime_error naming the file when it cannot be written whole; the previous file of
/// that name is then left as it was.
template <class Sim, class... Observers>
void save_checkpoint(const Sim& sim, const std::filesystem::path& file,
                     const Observers&... observers) {
  static_assert((checkpoint_detail::persists<Observers> && ...),
                "every observer given to a checkpoint needs a persist member (core/archive.hpp); "
                "wrap a function without state in every()");
  pebble::detail::archive_writer state;
  state(sim);
  state(static_cast<std::uint64_t>(sizeof...(Observers)));
  [[maybe_unused]] const auto add_observer = [&](const auto& observer) {
    pebble::detail::archive_writer part;
    part(observer);
    state(part.bytes());
  };
  (add_observer(observers), ...);
  const std::string description = Sim::bundle_description();
  std::string bytes(checkpoint_detail::magic);
  checkpoint_detail::append(bytes, checkpoint_format);
  checkpoint_detail::append(bytes, static_cast<std::uint64_t>(description.size()));
  bytes += description;
  checkpoint_detail::append(bytes, static_cast<std::uint64_t>(state.bytes().size()));
  checkpoint_detail::append(bytes, checkpoint_detail::checksum(state.bytes()));
  bytes += state.bytes();
  checkpoint_detail::write_atomically(file, bytes);
}

/// load_checkpoint from the bytes of a file already read (`name` names them in errors).
template <class Sim, class... Observers>
void load_checkpoint_bytes(Sim& sim, std::string_view bytes, const std::string& name,
                           Observers&... observers) {
  static_assert((checkpoint_detail::persists<Observers> && ...),
                "every observer given to a checkpoint needs a persist member (core/archive.hpp); "
                "wrap a function without state in every()");
  const auto refuse = [&](const std::string& why) {
    throw invalid_parameter(pebble::detail::concat("checkpoint ", name, ": ", why));
  };
  std::string_view rest = bytes;
  const auto take = [&](std::size_t size, const char* what) {
    if (rest.size() < size) refuse(pebble::detail::concat("it ends within its ", what));
    const std::string_view part = rest.substr(0, size);
    rest.remove_prefix(size);
    return part;
  };
  const auto take_number = [&](auto& value, const char* what) {
    const std::string_view part = take(sizeof value, what);
    std::memcpy(&value, part.data(), sizeof value);
  };
  if (take(checkpoint_detail::magic.size(), "header") != checkpoint_detail::magic)
    refuse("it is not a pebble checkpoint (no PEBBLECK header)");
  std::uint32_t format = 0;
  take_number(format, "header");
  if (format != checkpoint_format)
    refuse(pebble::detail::concat("it has format version ", format, "; this build reads version ",
                                  checkpoint_format, " only"));
  std::uint64_t length = 0, sum = 0;
  take_number(length, "header");
  if (length > rest.size()) refuse("it ends within its bundle description");
  const std::string_view description = take(static_cast<std::size_t>(length), "header");
  if (description != Sim::bundle_description()) {
    const auto [theirs, ours] =
        checkpoint_detail::first_difference(description, Sim::bundle_description());
    refuse(pebble::detail::concat("it was written by a simulation with ", theirs, "; this one has ",
                                  ours));
  }
  take_number(length, "header");
  take_number(sum, "header");
  if (rest.size() != length)
    refuse(pebble::detail::concat("its payload is ", rest.size(), " bytes long; the header says ",
                                  length, " (a truncated or extended file)"));
  if (checkpoint_detail::checksum(rest) != sum)
    refuse("its checksum does not match its payload (a corrupted file)");

  // Read into a copy first, so that a refusal leaves the simulation as it was; each observer's
  // state is read into a copy of it before it is read into the observer.
  Sim staged = sim;
  pebble::detail::archive_reader state(rest, name);
  state(staged);
  std::uint64_t count = 0;
  state(count);
  if (count != sizeof...(Observers))
    state.fail(pebble::detail::concat("it holds the states of ", count, " observers; ",
                                      sizeof...(Observers), " were given"));
  std::vector<std::string> parts(sizeof...(Observers));
  for (std::string& part : parts) state(part);
  if (!state.finished()) state.fail("its payload has bytes left over");
  const auto read_into = [&](auto& observer, const std::string& part) {
    pebble::detail::archive_reader reader(part, name);
    reader(observer);
    if (!reader.finished()) reader.fail("an observer's state has bytes left over");
  };
  std::size_t k = 0;
  [[maybe_unused]] const auto trial = [&](const auto& observer) {
    auto copy = observer;
    read_into(copy, parts[k++]);
  };
  (trial(observers), ...);
  sim = std::move(staged);
  k = 0;
  ((read_into(observers, parts[k]), ++k), ...);
}

/// Replaces the state of `sim` and of each observer by what `file` holds (written by
/// save_checkpoint with as many observers, of the same kinds, in the same order). `sim` must be
/// of the same bundle and hold the same walls with the same kinds of motion (their functions
/// are code, which a file cannot hold); its particles are replaced. Throws invalid_parameter
/// naming the file for a missing, foreign, truncated, corrupted or mismatched file, leaving
/// `sim` and the observers as they were.
template <class Sim, class... Observers>
void load_checkpoint(Sim& sim, const std::filesystem::path& file, Observers&... observers) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw invalid_parameter(
        pebble::detail::concat("checkpoint ", file.string(), ": cannot be opened"));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  load_checkpoint_bytes(sim, bytes, file.string(), observers...);
}

}  // namespace pebble::io
