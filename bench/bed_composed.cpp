// Settled bed, composed simulator, for the policies named by the macros PEBBLE_BENCH_CONTACT,
// PEBBLE_BENCH_ROLLING and optionally PEBBLE_BENCH_INTEGRATOR, PEBBLE_BENCH_LEDGER and
// PEBBLE_BENCH_LANES (the pair contacts in lanes; one translation unit per combination, as a host
// project would compile its one simulator).
#include <string>
#include <support/bed_benchmark.hpp>
#include <support/policy_product.hpp>

namespace {

using namespace pebble;
#ifndef PEBBLE_BENCH_INTEGRATOR
#define PEBBLE_BENCH_INTEGRATOR velocity_verlet
#endif
#ifndef PEBBLE_BENCH_LEDGER
#define PEBBLE_BENCH_LEDGER false
#endif
#ifndef PEBBLE_BENCH_LANES
#define PEBBLE_BENCH_LANES false
#endif
struct config : test::bundle<contact::PEBBLE_BENCH_CONTACT, rolling::PEBBLE_BENCH_ROLLING,
                             integrate::PEBBLE_BENCH_INTEGRATOR, PEBBLE_BENCH_LEDGER> {
  static constexpr bool vector_contacts = PEBBLE_BENCH_LANES;
};

/// The benchmark's name: law/rolling, then what differs from the default bundle. Built by
/// appending (GCC 12 warns falsely on operator+ here).
std::string name(std::size_t n) {
  std::string s = "bed/";
  s.append(config::contact::name).append("/").append(config::rolling::name);
  if (!std::is_same_v<config::integrator, integrate::velocity_verlet>)
    s.append("/").append(config::integrator::name);
  if (config::energy_ledger) s.append("/ledger");
  if (config::vector_contacts) s.append("/lanes");
  return s.append("/").append(std::to_string(n));
}

void composed(benchmark::State& state, std::size_t n) {
  const bench::bed_materials m;
  auto sim = bench::load_bed<config>(bench::cached_bed(n), m, test::test_law<config::contact>());
  for (int k = 0; k < bench::warm_up_steps; ++k) sim.step();
  for (auto _ : state) sim.step();
  const observables o = observe(sim);
  bench::report(state, n, static_cast<double>(o.particle_contacts + o.wall_contacts));
}

const bool registered = [] {
  for (std::size_t n : bench::bed_sizes)
    benchmark::RegisterBenchmark(name(n).c_str(), composed, n)->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
