// One and two threads on the settled beds of bench_clump_bed (spheres and tri-sphere clumps):
// how much a second thread gains per step. Counter body_step = time per body per step.
//
//   bench_threads --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
#include <benchmark/benchmark.h>

#include <string>
#include <support/shaped_bed.hpp>

namespace {

using namespace pebble;

template <class Shape>
void stepped(benchmark::State& state, const char* bed_name, Shape s, std::size_t n, double spacing,
             unsigned threads) {
  const bench::bed_materials m;
  auto sim = bench::load_shaped(bench::settled_shaped_bed(bed_name, s, n, spacing), s, m);
  sim.threads(threads);
  for (int k = 0; k < 200; ++k) sim.step();
  for (auto _ : state) sim.step();
  state.counters["body_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(n),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// "threads/<what>/<n>/<threads>", built by appending (GCC 12 warns falsely on operator+ here).
std::string label(const char* what, std::size_t n, unsigned threads) {
  std::string s = "threads/";
  s.append(what).append("/").append(std::to_string(n)).append("/").append(std::to_string(threads));
  return s;
}

const bool registered = [] {
  for (std::size_t n : {4000})
    for (unsigned threads : {1u, 2u}) {
      benchmark::RegisterBenchmark(label("sphere", n, threads).c_str(), stepped<shape::sphere>,
                                   "sphere", shape::sphere{0.005}, n, 1.05 * bench::bead_diameter,
                                   threads)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(label("tri_sphere_clump", n, threads).c_str(),
                                   stepped<shape::clump>, "tri_sphere", bench::tri_sphere(), n,
                                   1.6 * bench::bead_diameter, threads)
          ->Unit(benchmark::kMillisecond);
    }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
