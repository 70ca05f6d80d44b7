#pragma once
// An example's run to its end time that survives interruption: checkpoints every
// --checkpoint-minutes of wall-clock time into <out>/checkpoint.<step>.pebble (the newest two
// kept), one more on SIGINT (Ctrl-C) or SIGTERM before the program ends with exit code 130, and
// with --resume the run continues from the newest checkpoint, bit for bit, the observers (their
// schedules, frame numbers, CSV rows) included.
#include <pebble/io/checkpoints.hpp>
#include <pebble/observe/interrupt.hpp>

#include <algorithm>
#include <common/run_options.hpp>
#include <cstdio>
#include <cstdlib>

namespace examples {

/// Runs `sim` until it reaches opt.time with `observers` (each with a persist member, so that
/// a checkpoint holds their state too).
template <class Sim, class... Observers>
void run_checkpointed(Sim& sim, const run_options& opt, Observers&... observers) {
  pebble::catch_interrupts();
  const auto prefix = opt.out / "checkpoint";
  if (opt.resume) {
    const auto last = pebble::io::latest_checkpoint(prefix);
    if (last.empty()) {
      std::fprintf(stderr, "--resume: no checkpoint %s.<step>.pebble\n", prefix.string().c_str());
      std::exit(2);
    }
    pebble::io::load_checkpoint(sim, last, observers...);
    std::printf("resumed from %s at t = %.4f s\n", last.string().c_str(), sim.time());
  }
  pebble::io::checkpoints saver(prefix, {.every_seconds = 60 * opt.checkpoint_minutes, .keep = 2},
                                observers...);
  sim.run_until([](const Sim&) { return pebble::interrupted(); },
                std::max(0.0, opt.time - sim.time()), observers..., saver);
  if (!pebble::interrupted()) return;
  saver.write(sim);
  std::printf("interrupted at t = %.4f s; wrote %s; continue with --resume\n", sim.time(),
              saver.latest().string().c_str());
  std::exit(130);
}

}  // namespace examples
