#pragma once
// An example's run that survives interruption. A run is one or more phases (a pour, then the
// seating of a stamp, then its cycles), each run by run_phase: a checkpoint every
// --checkpoint-minutes of wall-clock time into <out>/<phase>.<step>.pebble (the newest two
// kept), one at the phase's end, and one more on SIGINT (Ctrl-C) or SIGTERM before the program
// ends with exit code 130. With --resume the program sets its scene up as usual and resumes in
// the newest phase that has a checkpoint: the phases before it are in that checkpoint, the
// phase continues from it bit for bit, its observers (their schedules, frame numbers, CSV
// rows, sums) included, and the phases after it run as usual. Resume with the options of the
// interrupted run: the particles come from the checkpoint, but the walls, the end time and the
// output directory from the command line.
#include <pebble/io/checkpoints.hpp>
#include <pebble/observe/interrupt.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace examples {

struct checkpointing {
  std::filesystem::path directory;
  double minutes = 10;  ///< wall-clock time between checkpoints
  bool resume = false;  ///< continue from the newest checkpoint in `directory`
};

/// Where a program given `phases` (in their order) resumes: the index of the newest phase with
/// a checkpoint, or phases.size() when it starts from the beginning.
inline std::size_t resume_phase(const checkpointing& c, const std::vector<std::string>& phases) {
  if (!c.resume) return phases.size();
  for (std::size_t k = phases.size(); k-- > 0;)
    if (!pebble::io::latest_checkpoint(c.directory / phases[k]).empty()) return k;
  std::printf("--resume: no checkpoint in %s; starting from the beginning\n",
              c.directory.string().c_str());
  return phases.size();
}

/// Runs phase `phase` of `sim` until done(sim) or until sim.time() reaches end_time(), with
/// `observers` (each with a persist member, so that the checkpoints hold their state too).
/// With `resume`, first loads the phase's newest checkpoint into sim and the observers;
/// end_time is asked after that (it may depend on what the checkpoint restored).
template <class Sim, class Done, class End, class... Observers>
void run_phase(Sim& sim, const checkpointing& c, const std::string& phase, bool resume,
               Done&& done, End&& end_time, Observers&... observers) {
  pebble::catch_interrupts();
  const auto prefix = c.directory / phase;
  if (resume) {
    const auto last = pebble::io::latest_checkpoint(prefix);
    pebble::io::load_checkpoint(sim, last, observers...);
    std::printf("resumed from %s at t = %.4f s\n", last.string().c_str(), sim.time());
  }
  pebble::io::checkpoints saver(prefix, {.every_seconds = 60 * c.minutes, .keep = 2},
                                observers...);
  const auto stop = [&](const Sim& s) { return pebble::interrupted() || done(s); };
  const double end = end_time();
  sim.run_until(stop, end > sim.time() ? end - sim.time() : 0.0, observers..., saver);
  saver.write(sim);
  if (!pebble::interrupted()) return;
  std::printf("interrupted at t = %.4f s; wrote %s; continue with --resume\n", sim.time(),
              saver.latest().string().c_str());
  std::exit(130);
}

/// A run of one phase, "checkpoint", to end_time.
template <class Sim, class... Observers>
void run_checkpointed(Sim& sim, const checkpointing& c, double end_time,
                      Observers&... observers) {
  run_phase(
      sim, c, "checkpoint", resume_phase(c, {"checkpoint"}) == 0,
      [](const Sim&) { return false; }, [=] { return end_time; }, observers...);
}

}  // namespace examples
