// How close the settled bed comes to this machine's limits (docs/benchmarks.md): the
// floating-point operations and bytes of a particle-step, and the rates they reach.
//
// The operations of a contact are counted, not estimated: the contact frame (pair_frame.hpp), the
// law and the rolling model (contact_kernel.hpp) and the loads' sums run on a number type that
// counts what it does, through the same templates the scalar and the vector path run. The
// candidate test and the body pass are counted by hand from their code (state/sphere_bodies.hpp,
// pair_frame.hpp's gap_between); the wall contacts are counted as pair contacts. The bytes are
// those of every array a step reads or writes, once each (written ones twice): the traffic of a
// step whose data stays in no cache between steps. The settled bed of bench_bed is then timed
// with the scalar and the vector path in interleaved rounds.
//
//   bench_operation_count [bodies] [rounds]
#include <pebble/core/lanes.hpp>

#include <cmath>
#include <cstdint>

namespace pebble::counting {

/// Operations done since the last reset: additions (subtractions included), multiplications,
/// divisions and square roots.
struct tally {
  std::uint64_t add = 0, mul = 0, div = 0, root = 0;
  std::uint64_t flops() const noexcept { return add + mul + div + root; }
};
inline tally operations;

/// A double that counts the arithmetic done on it.
struct counted {
  double v = 0;
  counted() = default;
  counted(double x) : v(x) {}  // NOLINT: stands in for double, literals included

  counted operator-() const noexcept { return {-v}; }
  counted& operator+=(counted o) noexcept { return *this = *this + o; }
  counted& operator-=(counted o) noexcept { return *this = *this - o; }
  counted& operator*=(counted o) noexcept { return *this = *this * o; }
  friend counted operator+(counted a, counted b) noexcept {
    ++operations.add;
    return {a.v + b.v};
  }
  friend counted operator-(counted a, counted b) noexcept {
    ++operations.add;
    return {a.v - b.v};
  }
  friend counted operator*(counted a, counted b) noexcept {
    ++operations.mul;
    return {a.v * b.v};
  }
  friend counted operator/(counted a, counted b) noexcept {
    ++operations.div;
    return {a.v / b.v};
  }
  friend bool operator<(counted a, counted b) noexcept { return a.v < b.v; }
  friend bool operator>(counted a, counted b) noexcept { return a.v > b.v; }
  friend bool operator<=(counted a, counted b) noexcept { return a.v <= b.v; }
  friend bool operator==(counted a, counted b) noexcept { return a.v == b.v; }
};
/// Found by argument-dependent lookup, as xsimd's is for a batch (lane_vec3::norm).
inline counted sqrt(counted a) noexcept {
  ++operations.root;
  return {std::sqrt(a.v)};
}

}  // namespace pebble::counting

// The lane functions for the counting type, declared before the laws that call them.
namespace pebble::lane {
using counting::counted;
template <>
struct vector_of<counted> {
  using type = lane_vec3<counted>;
};
inline counted choose(bool c, counted yes, counted no) noexcept {
  return c ? yes : no;
}
inline lane_vec3<counted> choose(bool c, const lane_vec3<counted>& yes,
                                 const lane_vec3<counted>& no) noexcept {
  return c ? yes : no;
}
inline counted max(counted a, counted b) noexcept {
  return a < b ? b : a;
}
inline counted min(counted a, counted b) noexcept {
  return b < a ? b : a;
}
inline counted sqrt(counted a) noexcept {
  return counting::sqrt(a);
}
template <class F>
counted each(counted a, F&& f) noexcept {
  return {f(a.v)};
}
}  // namespace pebble::lane

// clang-format off: the laws must come after the counting type's lane functions
#include <pebble/pebble.hpp>
// clang-format on

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <support/bed_benchmark.hpp>
#include <support/bundle.hpp>
#include <vector>

namespace {

using namespace pebble;
using counting::counted;
using cvec = lane_vec3<counted>;

/// The operations of one touching sphere-sphere contact that sticks, from its two bodies' state to
/// the loads summed on both: the frame, the law, the rolling model and the sums.
template <class Contact, class Rolling>
counting::tally pair_contact_operations(const Contact& law, const Rolling& model,
                                        const pair_constants<Contact, Rolling>& p) {
  const vec3 n = vec3(0.3, -0.2, 0.93).normalized();
  const double ri = 0.005, rj = 0.0048, overlap = 2e-6;
  const vec3 d = (ri + rj - overlap) * n;
  const auto c = [](const vec3& v) { return cvec{{v.x(), v.y(), v.z()}}; };
  const cvec offset = c(d), zero = cvec::Zero(), vi = c({1e-3, 0, -2e-3}), wi = c({0.1, 0.2, -0.1}),
             vj = c({0, 1e-3, 0}), wj = c({-0.2, 0, 0.1});
  const counted d2 = d.squaredNorm(), cri = ri, crj = rj, mass_sum = 1 / 1.3e-3 + 1 / 1.2e-3,
                share = 40.0;
  contact_history<Contact, Rolling, counted> history{};
  history.contact = {};
  if constexpr (requires { history.contact.displacement; })
    history.contact.displacement = c(1e-8 * n.cross(vec3::UnitX()));
  else
    history.contact.spring.displacement = c(1e-8 * n.cross(vec3::UnitX()));
  counting::operations = {};
  const detail::pair_normal<counted> g = detail::normal_of_pair(offset, d2, cri, crj, mass_sum);
  const auto levers = detail::levers_of_pair<true>(g, cri, crj, zero, zero, zero);
  const auto frame =
      detail::frame_of_pair<Rolling, true>(g, levers, vi, wi, vj, wj, vi, wi, vj, wj, share, share);
  const auto loads = detail::resolve_contact<true>(law, model, frame, p, history, {1e-6, 1e-6});
  auto [torque_on_i, taken_from_j] = levers.torques(loads.force_on_i);
  cvec force_i = zero, torque_i = zero, force_j = zero, torque_j = zero;
  force_i += loads.force_on_i;
  torque_i += torque_on_i;
  if constexpr (Rolling::active) {
    torque_i += loads.rolling.on_i;
    taken_from_j -= loads.rolling.on_j;
  }
  force_j -= loads.force_on_i;
  torque_j -= taken_from_j;
  return counting::operations;
}

// Counted by hand from their code:
/// the candidate test (gap_between): offset 3, squared norm 5, reach 1, its square 1;
constexpr double candidate_flops = 10;
/// the fused body pass of velocity Verlet for a sphere (advance: acceleration 6, half-kick 6,
/// drift 6, kick 6, angular acceleration 3, drift spin 6, spin 6, displacement test 8, finite
/// check 6) and its load correction (2 x 10).
constexpr double body_flops = 53 + 20;
/// The bytes of a step per body (velocity Verlet, sphere): read only radius, inverse mass,
/// inverse inertia (3 x 8), material (4), the list's reference position (24); read and written
/// position, velocity, spin, force, torque, the previous force and torque (7 x 24) and the drift
/// velocities (48). Per list candidate: its neighbour (4) and history (24, read and written);
/// per row its start (4); per wall candidate its element (4) and history (24, both ways).
constexpr double body_bytes = 3 * 8 + 4 + 24 + 2 * (7 * 24 + 48) + 4;
constexpr double candidate_bytes = 4 + 2 * 24;

struct beds_config : test::bundle<contact::hertz_mindlin, rolling::none> {};
struct beds_lanes : beds_config {
  static constexpr bool vector_contacts = true;
};

template <class Cfg>
double seconds_per_step(simulation<Cfg>& sim, int steps) {
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) sim.step();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / steps;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::stoul(argv[1]) : 4000;
  const int rounds = argc > 2 ? std::stoi(argv[2]) : 7;
  const bench::bed_materials m;
  auto scalar = bench::load_bed<beds_config>(bench::cached_bed(n), m);
  auto lanes = bench::load_bed<beds_lanes>(bench::cached_bed(n), m);
  for (int k = 0; k < bench::warm_up_steps; ++k) {
    scalar.step();
    lanes.step();
  }
  const observables o = observe(scalar);
  const double bodies = static_cast<double>(n);
  const double candidates = static_cast<double>(scalar.pair_candidates()) / bodies;
  const double pairs = static_cast<double>(o.particle_contacts) / bodies;
  const double walls = static_cast<double>(o.wall_contacts) / bodies;

  const auto& entry = scalar.pairs()(m.glass, m.glass);
  // The bed's laws are the defaults (bench::load_bed).
  const counting::tally pair =
      pair_contact_operations(contact::hertz_mindlin{}, rolling::none{}, entry);
  const double contact_flops = static_cast<double>(pair.flops());
  const double flops = body_flops + candidates * candidate_flops + (pairs + walls) * contact_flops;
  const double bytes = body_bytes + candidates * candidate_bytes + walls * candidate_bytes;

  std::vector<double> scalar_time, lane_time;
  const int steps = static_cast<int>(std::max<std::size_t>(50, 400000 / n));
  for (int r = 0; r < rounds; ++r) {
    scalar_time.push_back(seconds_per_step(scalar, steps));
    lane_time.push_back(seconds_per_step(lanes, steps));
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double ts = median(scalar_time) / bodies, tl = median(lane_time) / bodies;
  std::printf("settled bed of %zu spheres, Hertz-Mindlin, no rolling, velocity Verlet\n", n);
  std::printf("per body: %.2f list candidates, %.2f pair contacts, %.2f wall contacts\n",
              candidates, pairs, walls);
  std::printf(
      "one sticking contact: %llu additions, %llu multiplications, %llu divisions, %llu "
      "square roots: %llu flops\n",
      static_cast<unsigned long long>(pair.add), static_cast<unsigned long long>(pair.mul),
      static_cast<unsigned long long>(pair.div), static_cast<unsigned long long>(pair.root),
      static_cast<unsigned long long>(pair.flops()));
  std::printf(
      "per particle-step: %.0f flops (body pass %.0f, candidate tests %.0f, contacts %.0f), "
      "%.0f bytes\n",
      flops, body_flops, candidates * candidate_flops, (pairs + walls) * contact_flops, bytes);
  for (const auto& [name, t] : {std::pair{"scalar", ts}, std::pair{"lanes", tl}})
    std::printf(
        "%s path: %.1f ns per particle-step (median of %d rounds): %.2f Gflop/s, %.2f "
        "GB/s\n",
        name, t * 1e9, rounds, flops / t * 1e-9, bytes / t * 1e-9);
  return 0;
}
