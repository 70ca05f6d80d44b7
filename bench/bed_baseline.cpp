// Settled bed, hand-written Hertz-Mindlin baseline (baseline/hertz_bed.hpp), scalar and in
// lanes.
#include <baseline/hertz_bed.hpp>
#include <string>
#include <support/bed_benchmark.hpp>

namespace {

using namespace pebble;

void baseline(benchmark::State& state, std::size_t n, bool lanes) {
  const bench::bed& b = bench::cached_bed(n);
  const bench::bed_materials m;
  // The composed simulator's own setup gives the constants: the same pair coefficients, time
  // step and skin.
  auto sim = bench::baseline_for(b, m, bench::load_bed<bench::bed_config>(b, m), lanes);
  for (int k = 0; k < bench::warm_up_steps; ++k) sim.step();
  for (auto _ : state) sim.step();
  bench::report(state, n, static_cast<double>(sim.touching()));
}

const bool registered = [] {
  for (std::size_t n : bench::bed_sizes)
    for (bool lanes : {false, true})
      benchmark::RegisterBenchmark(("bed/baseline_hertz_mindlin/none/" +
                                    std::string(lanes ? "lanes/" : "") + std::to_string(n))
                                       .c_str(),
                                   baseline, n, lanes)
          ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
