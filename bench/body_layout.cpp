// Whether the sphere bodies' arrays should be stored component by component for lanes
// (docs/benchmarks.md): the fused body pass of velocity Verlet (state/sphere_bodies.hpp,
// advance) on 16 000 spheres, written out with the same arithmetic per body:
//  - as pebble stores the bodies, arrays of 3-vectors (x y z x y z ...), one body at a time;
//  - on separate x, y and z arrays, one body at a time (what the compiler makes of it);
//  - on separate arrays, a batch of bodies per xsimd lane set;
// and pebble's own two passes on its sphere_bodies: the scalar one and the one in lanes on the
// arrays of 3-vectors (state/sphere_lanes.hpp, taken with vector_contacts).
// The positions, velocities and spins all compute are the same to the bit (checked below);
// only the order of the finiteness checksum's sum differs. Counter body = time per body.
//
//   bench_body_layout --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
#include <pebble/core/vec3.hpp>
#include <pebble/state/sphere_lanes.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>
#include <xsimd/xsimd.hpp>

namespace {

using pebble::vec3;
constexpr std::size_t bodies = 16000;
constexpr double before = 0.5e-5, drift_time = 1e-5, after = 0.5e-5, spin_time = 1e-5;

/// The random state every layout starts from.
struct start {
  std::vector<vec3> x, v, w, f, t, reference;
  std::vector<double> inverse_mass, inverse_inertia;
  start() {
    std::mt19937 random(3);
    std::uniform_real_distribution<double> u(-1, 1);
    const auto any = [&] { return vec3(u(random), u(random), u(random)); };
    for (std::size_t i = 0; i < bodies; ++i) {
      x.push_back(any());
      v.push_back(any());
      w.push_back(10 * any());
      f.push_back(1e-2 * any());
      t.push_back(1e-6 * any());
      reference.push_back(x.back() + 1e-4 * any());
      inverse_mass.push_back(1 / (1e-3 * (1.5 + u(random))));
      inverse_inertia.push_back(1 / (1e-8 * (1.5 + u(random))));
    }
  }
};

/// pebble's layout: arrays of 3-vectors.
struct vectors : start {
  std::vector<vec3> drift_v, drift_w;
  vectors() : drift_v(bodies), drift_w(bodies) {}

  double advance(const vec3& gravity) {
    double largest = 0, checksum = 0;
    for (std::size_t i = 0; i < bodies; ++i) {
      const vec3 a = gravity + inverse_mass[i] * f[i];
      const vec3 vh = v[i] + before * a;
      x[i] += drift_time * vh;
      v[i] = vh + after * a;
      const vec3 alpha = inverse_inertia[i] * t[i];
      drift_v[i] = vh;
      drift_w[i] = w[i] + before * alpha;
      w[i] += spin_time * alpha;
      largest = std::max(largest, (x[i] - reference[i]).squaredNorm());
      checksum += v[i].sum() + w[i].sum();
    }
    return std::isfinite(checksum) ? largest : -1;
  }
};

/// Component arrays: c[k][i] is component k of body i.
struct components {
  std::vector<double> c[3];
  explicit components(const std::vector<vec3>& from) {
    for (int k = 0; k < 3; ++k)
      for (const vec3& p : from) c[k].push_back(p[k]);
  }
  vec3 at(std::size_t i) const { return {c[0][i], c[1][i], c[2][i]}; }
};

struct separate {
  components x, v, w, f, t, reference, drift_v, drift_w;
  std::vector<double> inverse_mass, inverse_inertia;
  explicit separate(const start& s)
      : x(s.x),
        v(s.v),
        w(s.w),
        f(s.f),
        t(s.t),
        reference(s.reference),
        drift_v(s.v),
        drift_w(s.w),
        inverse_mass(s.inverse_mass),
        inverse_inertia(s.inverse_inertia) {}

  double advance(const vec3& gravity) {
    double largest = 0, checksum = 0;
    for (std::size_t i = 0; i < bodies; ++i) {
      double moved = 0;
      for (int k = 0; k < 3; ++k) {
        const double a = gravity[k] + inverse_mass[i] * f.c[k][i];
        const double vh = v.c[k][i] + before * a;
        x.c[k][i] += drift_time * vh;
        v.c[k][i] = vh + after * a;
        const double alpha = inverse_inertia[i] * t.c[k][i];
        drift_v.c[k][i] = vh;
        drift_w.c[k][i] = w.c[k][i] + before * alpha;
        w.c[k][i] += spin_time * alpha;
        const double d = x.c[k][i] - reference.c[k][i];
        moved += d * d;
      }
      largest = std::max(largest, moved);
      checksum += (v.c[0][i] + v.c[1][i] + v.c[2][i]) + (w.c[0][i] + w.c[1][i] + w.c[2][i]);
    }
    return std::isfinite(checksum) ? largest : -1;
  }

  /// The same pass, a batch of bodies per step of the loop (bodies is a multiple of 8).
  double advance_in_lanes(const vec3& gravity) {
    using batch = xsimd::batch<double>;
    constexpr std::size_t width = batch::size;
    batch largest(0.0), checksum(0.0);
    for (std::size_t i = 0; i < bodies; i += width) {
      const batch im = batch::load_unaligned(&inverse_mass[i]);
      const batch ii = batch::load_unaligned(&inverse_inertia[i]);
      batch moved(0.0), sum(0.0);
      for (int k = 0; k < 3; ++k) {
        const batch a = gravity[k] + im * batch::load_unaligned(&f.c[k][i]);
        const batch vh = batch::load_unaligned(&v.c[k][i]) + before * a;
        const batch xn = batch::load_unaligned(&x.c[k][i]) + drift_time * vh;
        xn.store_unaligned(&x.c[k][i]);
        const batch vn = vh + after * a;
        vn.store_unaligned(&v.c[k][i]);
        const batch alpha = ii * batch::load_unaligned(&t.c[k][i]);
        vh.store_unaligned(&drift_v.c[k][i]);
        const batch wk = batch::load_unaligned(&w.c[k][i]);
        (wk + before * alpha).store_unaligned(&drift_w.c[k][i]);
        const batch wn = wk + spin_time * alpha;
        wn.store_unaligned(&w.c[k][i]);
        const batch d = xn - batch::load_unaligned(&reference.c[k][i]);
        moved += d * d;
        sum += vn + wn;
      }
      largest = xsimd::select(largest < moved, moved, largest);
      checksum += sum;
    }
    alignas(64) double lanes[width];
    largest.store_aligned(lanes);
    return std::isfinite(xsimd::hadd(checksum)) ? *std::max_element(lanes, lanes + width) : -1;
  }
};

/// pebble's sphere store, filled with the same start.
struct store : start {
  pebble::state::sphere_bodies<true> b;
  std::vector<vec3> reference_positions;
  store() {
    b.position = x;
    b.velocity = v;
    b.angular_velocity = w;
    b.force = f;
    b.torque = t;
    b.inverse_mass = inverse_mass;
    b.inverse_inertia = inverse_inertia;
    b.drifted.velocity.resize(bodies);
    b.drifted.angular_velocity.resize(bodies);
    reference_positions = reference;
  }
  double advance(const vec3& gravity, bool lanes) {
    const pebble::index_range all{0, static_cast<std::uint32_t>(bodies)};
    const auto report =
        lanes ? pebble::state::advance_in_lanes(b, before, drift_time, after, gravity,
                                                reference_positions, all)
              : b.advance(before, drift_time, after, gravity, reference_positions, all);
    return report.finite ? report.largest_displacement2 : -1;
  }
};

const vec3 gravity(0, 0, -9.81);

void arrays_of_vectors(benchmark::State& state) {
  vectors b;
  for (auto _ : state) benchmark::DoNotOptimize(b.advance(gravity));
  state.counters["body"] =
      benchmark::Counter(static_cast<double>(state.iterations() * bodies),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
void component_arrays(benchmark::State& state) {
  separate b{start{}};
  for (auto _ : state) benchmark::DoNotOptimize(b.advance(gravity));
  state.counters["body"] =
      benchmark::Counter(static_cast<double>(state.iterations() * bodies),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
void component_arrays_in_lanes(benchmark::State& state) {
  separate b{start{}};
  for (auto _ : state) benchmark::DoNotOptimize(b.advance_in_lanes(gravity));
  state.counters["body"] =
      benchmark::Counter(static_cast<double>(state.iterations() * bodies),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
template <bool Lanes>
void sphere_bodies(benchmark::State& state) {
  store b;
  for (auto _ : state) benchmark::DoNotOptimize(b.advance(gravity, Lanes));
  state.counters["body"] =
      benchmark::Counter(static_cast<double>(state.iterations() * bodies),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(arrays_of_vectors);
BENCHMARK(component_arrays);
BENCHMARK(component_arrays_in_lanes);
BENCHMARK(sphere_bodies<false>)->Name("sphere_bodies_scalar");
BENCHMARK(sphere_bodies<true>)->Name("sphere_bodies_in_lanes");

/// The three layouts must compute the same bodies, or the comparison means nothing.
const bool checked = [] {
  vectors a;
  separate b{start{}}, c{start{}};
  store d, e;
  for (int step = 0; step < 10; ++step) {
    a.advance(gravity);
    b.advance(gravity);
    c.advance_in_lanes(gravity);
    // With fused multiply-adds the two may contract the squared norm differently.
    const double scalar = d.advance(gravity, false), lanes = e.advance(gravity, true);
#ifdef __FMA__
    if (std::abs(lanes - scalar) > 1e-12 * scalar) {
#else
    if (lanes != scalar) {
#endif
      std::fprintf(stderr, "body_layout: pebble's two passes report different displacements\n");
      std::exit(1);
    }
  }
  for (std::size_t i = 0; i < bodies; ++i)
    if (a.x[i] != b.x.at(i) || a.x[i] != c.x.at(i) || a.v[i] != c.v.at(i) || a.w[i] != c.w.at(i) ||
        a.drift_w[i] != c.drift_w.at(i) || a.x[i] != d.b.position[i] || a.x[i] != e.b.position[i] ||
        a.v[i] != e.b.velocity[i] || a.w[i] != e.b.angular_velocity[i] ||
        a.drift_w[i] != e.b.drifted.angular_velocity[i]) {
      std::fprintf(stderr, "body_layout: the layouts disagree at body %zu\n", i);
      std::exit(1);
    }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
