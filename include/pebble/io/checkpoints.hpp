#pragma once
// checkpoints: an observer for simulation::run that writes checkpoints (io/checkpoint.hpp)
// every N steps and/or every T seconds of wall-clock time, keeping the newest K files, named
// "<prefix>.<step, 12 digits>.pebble". latest_checkpoint(prefix) finds the newest one to
// continue from.
//
//   io::checkpoints saver("run/pour", {.every_steps = 100000, .keep = 3}, inlet);
//   if (auto last = io::latest_checkpoint("run/pour"); !last.empty())
//     io::load_checkpoint(sim, last, inlet);
//   sim.run(10.0, inlet, saver);
#include <pebble/core/error.hpp>
#include <pebble/io/checkpoint.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace pebble::io {

struct checkpoint_schedule {
  std::uint64_t every_steps = 0;  ///< write every this many steps (0: not by steps)
  double every_seconds = 0;       ///< write when this much wall-clock time has passed (0: not)
  unsigned keep = 2;              ///< the newest files kept, >= 1
};

namespace checkpoint_detail {

/// The checkpoints of `prefix` on disk, oldest first, with their steps.
inline std::vector<std::pair<std::uint64_t, std::filesystem::path>> files_of(
    const std::filesystem::path& prefix) {
  std::vector<std::pair<std::uint64_t, std::filesystem::path>> out;
  const std::filesystem::path dir = prefix.has_parent_path() ? prefix.parent_path() : ".";
  const std::string stem = prefix.filename().string() + ".";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    constexpr std::size_t digits = 12;
    const std::string_view suffix = ".pebble";
    if (name.size() != stem.size() + digits + suffix.size() || name.rfind(stem, 0) != 0 ||
        name.substr(stem.size() + digits) != suffix)
      continue;
    const std::string step = name.substr(stem.size(), digits);
    if (!std::all_of(step.begin(), step.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    out.emplace_back(std::stoull(step), entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace checkpoint_detail

/// The newest checkpoint "<prefix>.<step>.pebble" on disk (the highest step), or an empty path.
inline std::filesystem::path latest_checkpoint(const std::filesystem::path& prefix) {
  const auto files = checkpoint_detail::files_of(prefix);
  return files.empty() ? std::filesystem::path{} : files.back().second;
}

template <class... Observers>
class checkpoints {
 public:
  /// Writes the simulation with `observers` (their states, see save_checkpoint) as scheduled.
  /// Throws invalid_parameter for a schedule that never writes or keeps no file.
  checkpoints(std::filesystem::path prefix, checkpoint_schedule schedule,
              const Observers&... observers)
      : prefix_(std::move(prefix)), schedule_(schedule), observers_(&observers...) {
    if (schedule.every_steps == 0 && !(schedule.every_seconds > 0))
      throw invalid_parameter(
          "checkpoints: every_steps = 0 and every_seconds = 0 never write; set one of them "
          "(every_steps in [1, inf), every_seconds in (0, inf))");
    pebble::detail::require_non_negative("checkpoints: every_seconds", schedule.every_seconds);
    if (schedule.keep == 0)
      throw invalid_parameter("checkpoints: keep = 0 files; allowed range [1, inf)");
  }

  /// Called by run after every step (and before the first, when it only starts the clock):
  /// writes a checkpoint when one is due.
  template <class Sim>
  void operator()(const Sim& sim) {
    if (!started_) {
      started_ = true;
      last_write_ = clock::now();
      return;
    }
    if (due(sim)) write(sim);
  }

  /// Whether a call now would write, or start the clock (observe/scheduled.hpp).
  template <class Sim>
  bool due(const Sim& sim) const {
    if (!started_) return true;
    const bool by_steps = schedule_.every_steps > 0 && sim.steps() % schedule_.every_steps == 0;
    return by_steps || (schedule_.every_seconds > 0 &&
                        std::chrono::duration<double>(clock::now() - last_write_).count() >=
                            schedule_.every_seconds);
  }

  /// Writes a checkpoint of `sim` now and removes all but the newest `keep`.
  template <class Sim>
  void write(const Sim& sim) {
    char step[32];
    std::snprintf(step, sizeof step, ".%012llu.pebble",
                  static_cast<unsigned long long>(sim.steps()));
    std::filesystem::path file = prefix_;
    file += step;
    std::apply([&](const auto*... o) { save_checkpoint(sim, file, *o...); }, observers_);
    latest_ = file;
    ++written_;
    last_write_ = clock::now();
    const auto files = checkpoint_detail::files_of(prefix_);
    for (std::size_t k = 0; k + schedule_.keep < files.size(); ++k)
      std::filesystem::remove(files[k].second);
  }

  /// The file written last by this observer (empty before the first).
  const std::filesystem::path& latest() const noexcept { return latest_; }
  std::uint64_t written() const noexcept { return written_; }

 private:
  using clock = std::chrono::steady_clock;

  std::filesystem::path prefix_;
  checkpoint_schedule schedule_;
  std::tuple<const Observers*...> observers_;
  std::filesystem::path latest_;
  std::uint64_t written_ = 0;
  clock::time_point last_write_{};
  bool started_ = false;
};

template <class... Observers>
checkpoints(std::filesystem::path, checkpoint_schedule, const Observers&...)
    -> checkpoints<Observers...>;

}  // namespace pebble::io
