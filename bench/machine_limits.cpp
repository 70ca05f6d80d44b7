// The two limits a contact kernel runs against on this machine, measured in the same run as the
// kernel's own figures (docs/benchmarks.md, "How close to the limit"):
// - memory bandwidth, a STREAM-like triad a[i] = b[i] + s c[i] over arrays far larger than the
//   last-level cache, counted as STREAM counts it (24 bytes per element: two loads, one store;
//   the write-allocate read is not counted);
// - peak double-precision rate, independent chains of fused multiply-adds in registers (2 flops
//   each), once in scalar doubles and once in the widest lanes the build targets.
// The lanes are std::experimental::simd's native width: 8 with -march=native on an AVX-512
// machine, 2 in a portable x86-64 build; the benchmark's name says which.
//
//   bench_machine_limits --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
#include <benchmark/benchmark.h>

#include <cstddef>
#include <experimental/simd>
#include <string>
#include <vector>

namespace {

namespace stdx = std::experimental;

void triad(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double s = 3.0;
  for (auto _ : state) {
    double* __restrict out = a.data();
    const double* __restrict left = b.data();
    const double* __restrict right = c.data();
    for (std::size_t i = 0; i < n; ++i) out[i] = left[i] + s * right[i];
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  const double bytes = 24.0 * static_cast<double>(n);
  state.counters["bytes_per_s"] =
      benchmark::Counter(bytes * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate, benchmark::Counter::kIs1024);
}

/// Chains independent multiply-adds (one fused instruction each where the target has FMA, a
/// multiply and an add otherwise): enough of them to cover the unit's latency times its issue
/// width (4 cycles x 2 units on current x86 cores; 12 leaves room).
/// The scalar form keeps GCC from packing its chains into lanes (which would measure two long
/// vector chains instead).
template <class Number>
[[gnu::optimize("no-tree-vectorize")]] void peak_fma(benchmark::State& state) {
  constexpr int chains = 12;
  constexpr long rounds = 1 << 16;
  Number acc[chains];
  for (int k = 0; k < chains; ++k) acc[k] = Number(1.0 + 1e-3 * k);
  const Number scale(0.999999), shift(1e-7);
  for (auto _ : state) {
    for (long i = 0; i < rounds; ++i)
      for (int k = 0; k < chains; ++k) acc[k] = acc[k] * scale + shift;
    for (auto& value : acc) benchmark::DoNotOptimize(value);
  }
  const double lanes = static_cast<double>(sizeof(Number) / sizeof(double));
  state.counters["flops_per_s"] =
      benchmark::Counter(2.0 * lanes * chains * rounds * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

const bool registered = [] {
  // 3 arrays of 2^24 doubles: 384 MiB, twelve times the last-level cache.
  benchmark::RegisterBenchmark("limits/triad", triad)->Arg(1 << 24)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("limits/peak_fma/scalar", peak_fma<double>);
  using lanes = stdx::native_simd<double>;
  const std::string name = "limits/peak_fma/lanes_" + std::to_string(lanes::size());
  benchmark::RegisterBenchmark(name.c_str(), peak_fma<lanes>);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
