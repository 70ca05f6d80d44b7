// Which SIMD layer carries pebble's vector contact kernels: the arithmetic of a Hertz-Mindlin
// contact (normal force with its dashpot, tangential spring with the Coulomb cap, the spring's
// projection into the tangent plane) written once over a number type and run over a batch of
// contacts stored as separate arrays, with plain doubles, std::experimental::simd (GCC's
// <experimental/simd>) and xsimd (Debian's libxsimd-dev). The inputs are already in lanes, so
// the figures bound what lanes gain on the arithmetic alone; gathering a contact's state from
// the bodies is not in them. Counter contact = time per contact.
//
//   bench_lane_layers --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <experimental/simd>
#include <random>
#include <string>
#include <vector>
#include <xsimd/xsimd.hpp>

namespace {

namespace stdx = std::experimental;

// The three spellings of a lane-wise choice and of the lanes' width.
inline double choose(bool condition, double yes, double no) {
  return condition ? yes : no;
}
template <class T, class Abi>
stdx::simd<T, Abi> choose(const stdx::simd_mask<T, Abi>& condition, const stdx::simd<T, Abi>& yes,
                          stdx::simd<T, Abi> no) {
  stdx::where(condition, no) = yes;
  return no;
}
template <class T, class A>
xsimd::batch<T, A> choose(const xsimd::batch_bool<T, A>& condition, const xsimd::batch<T, A>& yes,
                          const xsimd::batch<T, A>& no) {
  return xsimd::select(condition, yes, no);
}

template <class Number>
struct lanes_of {
  static constexpr std::size_t width = 1;
  static Number load(const double* p) { return *p; }
  static void store(const Number& v, double* p) { *p = v; }
};
template <class T, class Abi>
struct lanes_of<stdx::simd<T, Abi>> {
  using number = stdx::simd<T, Abi>;
  static constexpr std::size_t width = number::size();
  static number load(const double* p) { return number(p, stdx::element_aligned); }
  static void store(const number& v, double* p) { v.copy_to(p, stdx::element_aligned); }
};
template <class T, class A>
struct lanes_of<xsimd::batch<T, A>> {
  using number = xsimd::batch<T, A>;
  static constexpr std::size_t width = number::size;
  static number load(const double* p) { return number::load_unaligned(p); }
  static void store(const number& v, double* p) { v.store_unaligned(p); }
};

struct contacts {
  std::size_t size;
  std::vector<double> overlap, normal_speed, radius, mass;
  std::vector<double> n[3], velocity[3], spring[3], slide[3];
  std::vector<double> normal_force, tangential[3];

  explicit contacts(std::size_t count) : size(count) {
    std::mt19937 random(1);
    std::uniform_real_distribution<double> u(-1, 1);
    auto fill = [&](std::vector<double>& v, double centre, double spread) {
      v.resize(count);
      for (double& x : v) x = centre + spread * u(random);
    };
    fill(overlap, 1e-6, 0.9e-6);
    fill(normal_speed, 0, 1e-2);
    fill(radius, 2.5e-3, 0);
    fill(mass, 6.5e-4, 0);
    for (int a = 0; a < 3; ++a) {
      fill(n[a], 0, 1);
      fill(velocity[a], 0, 1e-2);
      fill(spring[a], 0, 2e-6);
      fill(slide[a], 0, 1e-9);
      fill(tangential[a], 0, 0);
    }
    fill(normal_force, 0, 0);
    for (std::size_t k = 0; k < count; ++k) {
      const double norm = std::sqrt(n[0][k] * n[0][k] + n[1][k] * n[1][k] + n[2][k] * n[2][k]);
      for (auto& axis : n) axis[k] /= norm;
    }
  }
};

/// The contact arithmetic, written once for every number type.
template <class Number>
void hertz_mindlin_lanes(contacts& c, std::size_t k) {
  using L = lanes_of<Number>;
  using std::sqrt;
  constexpr double young = 1.2e8, shear = 4.6e7, normal_damping = 0.55, tangential_damping = 1.1,
                   shear_root = 0.62, friction = 0.5;
  const Number overlap = L::load(&c.overlap[k]), speed = L::load(&c.normal_speed[k]);
  const Number contact_radius = sqrt(L::load(&c.radius[k]) * overlap);
  const Number normal_stiffness = 2 * young * contact_radius;
  const Number tangential_stiffness = 8 * shear * contact_radius;
  const Number root = sqrt(normal_stiffness * L::load(&c.mass[k]));
  const Number elastic = (2.0 / 3.0) * normal_stiffness * overlap;
  const Number pushed = elastic + normal_damping * root * speed;
  const Number normal = choose(pushed > 0, pushed, Number(0.0));
  Number n[3], xi[3], f[3];
  for (int a = 0; a < 3; ++a) {
    n[a] = L::load(&c.n[a][k]);
    xi[a] = L::load(&c.spring[a][k]);
  }
  const Number along = xi[0] * n[0] + xi[1] * n[1] + xi[2] * n[2];
  const Number viscous = -tangential_damping * (2 * shear_root) * root;
  for (int a = 0; a < 3; ++a) {
    xi[a] = xi[a] - along * n[a] + L::load(&c.slide[a][k]);
    f[a] = viscous * L::load(&c.velocity[a][k]) - tangential_stiffness * xi[a];
  }
  const Number f2 = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
  const Number limit = friction * normal;
  const auto sliding = f2 > limit * limit;
  const Number scale = choose(sliding, limit / sqrt(f2), Number(1.0));
  const Number spring_scale = -1.0 / tangential_stiffness;
  for (int a = 0; a < 3; ++a) {
    f[a] = f[a] * scale;
    L::store(choose(sliding, f[a] * spring_scale, xi[a]), &c.spring[a][k]);
    L::store(f[a], &c.tangential[a][k]);
  }
  L::store(normal, &c.normal_force[k]);
}

template <class Number>
void run(benchmark::State& state) {
  contacts c(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    for (std::size_t k = 0; k + lanes_of<Number>::width <= c.size; k += lanes_of<Number>::width)
      hertz_mindlin_lanes<Number>(c, k);
    benchmark::DoNotOptimize(c.tangential[0].data());
    benchmark::ClobberMemory();
  }
  state.counters["contact"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(c.size),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

const bool registered = [] {
  constexpr long count = 4096;  // 4096 contacts' state: 0.6 MiB, in the L2 cache
  benchmark::RegisterBenchmark("lanes/scalar", run<double>)->Arg(count);
  using native = stdx::native_simd<double>;
  benchmark::RegisterBenchmark(
      ("lanes/std_experimental_simd_" + std::to_string(native::size())).c_str(), run<native>)
      ->Arg(count);
  using batch = xsimd::batch<double>;
  benchmark::RegisterBenchmark(("lanes/xsimd_" + std::to_string(batch::size)).c_str(), run<batch>)
      ->Arg(count);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
