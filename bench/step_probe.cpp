// Runs a fixed number of steps of the settled bed with the hand-written baseline or with the
// composed Hertz-Mindlin simulator, and prints the wall time of the steps alone. bench/overhead.sh
// runs it under callgrind for instruction counts (which do not depend on what else the machine
// is doing) and alternately for wall times.
//
// With "_lanes" both evaluate their sphere-sphere contacts in lanes (vector_contacts; the
// baseline's hand-written vector loop).
//
//   bench_step_probe baseline|composed|baseline_lanes|composed_lanes <particles> <steps>
#include <baseline/hertz_bed.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <support/bundle.hpp>
#include <support/settled_bed.hpp>

namespace {

/// Runs f `steps` times and prints the elapsed seconds.
template <class F>
void timed(int steps, F&& f) {
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) f();
  std::printf("%.6f\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

struct in_lanes : pebble::test::bundle<> {
  static constexpr bool vector_contacts = true;
};

/// Times `steps` steps of the composed simulator of Cfg or of the baseline built from it.
template <class Cfg>
void probe(const pebble::bench::bed& b, bool baseline, int steps) {
  using namespace pebble;
  const bench::bed_materials m;
  auto sim = bench::load_bed<Cfg>(b, m);
  if (!baseline) {
    timed(steps, [&] { sim.step(); });
  } else {
    auto base = bench::baseline_for(b, m, sim, Cfg::vector_contacts);
    timed(steps, [&] { base.step(); });
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace pebble;
  if (argc != 4) {
    std::fprintf(stderr,
                 "usage: %s baseline|composed|baseline_lanes|composed_lanes <particles> <steps>\n",
                 argv[0]);
    return 2;
  }
  const std::string which = argv[1];
  const auto n = static_cast<std::size_t>(std::atol(argv[2]));
  const int steps = std::atoi(argv[3]);
  const bench::bed b = bench::settled_bed(n);
  const bool lanes = which.ends_with("_lanes");
  const bool baseline = which.starts_with("baseline");
  if (lanes)
    probe<in_lanes>(b, baseline, steps);
  else
    probe<test::bundle<>>(b, baseline, steps);
}
