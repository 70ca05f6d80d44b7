// Cost per body of the body passes (docs/benchmarks.md): one orientation update for each
// rotation scheme, on the batch layout the clump state uses, and the fused advance (kicks,
// drift, turn, element placement) of tri-sphere clumps, scalar and in lanes. 4096 bodies with
// random orientations and angular momenta turning by about 0.01 rad per step, as in a dense DEM
// bed.
#include <pebble/clumps.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using namespace pebble;
namespace rotation = pebble::integrate::rotation;

struct batch {
  std::vector<rotation::quaternion> orientation;
  std::vector<vec3> momentum;
  std::vector<vec3> inverse_principal;

  explicit batch(std::size_t n, const vec3& inverse) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t b = 0; b < n; ++b) {
      orientation.push_back(
          rotation::quaternion(u(random), u(random), u(random), u(random)).normalized());
      momentum.push_back(vec3(u(random), u(random), u(random)).normalized() / inverse.maxCoeff());
      inverse_principal.push_back(inverse);
    }
  }
};

/// Drifts every body by h = 0.01 / |w|: a turn of about 0.01 rad.
template <class Rotation>
void turn(benchmark::State& state, const vec3& inverse) {
  batch b(4096, inverse);
  const double h = 0.01;
  for (auto _ : state) {
    std::size_t i = 0;
    constexpr int lanes = 8;
    if constexpr (requires(rotation::quaternion * q, const vec3* l, const vec3* i) {
                    Rotation::template drift_lanes<lanes>(q, l, i, h);
                  }) {
      for (; i + lanes <= b.orientation.size(); i += lanes)
        Rotation::template drift_lanes<lanes>(&b.orientation[i], &b.momentum[i],
                                              &b.inverse_principal[i], h);
    }
    for (; i < b.orientation.size(); ++i)
      b.orientation[i] =
          Rotation::drift(b.orientation[i], b.momentum[i], b.inverse_principal[i], h);
    benchmark::DoNotOptimize(b.orientation.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(b.orientation.size()));
}

/// One advance of 4096 tri-sphere clumps (3 elements each) under random loads; with Lanes,
/// the pass in lanes that bundles with vector_contacts take (state/clump_lanes.hpp).
template <class Rotation, bool Lanes = false>
void advance(benchmark::State& state) {
  const double side = 0.005, height = side * std::sqrt(3.0) / 2;
  const vec3 centroid(side / 2, height / 3, 0);
  const shape::clump tri("tri-sphere", {{vec3(0, 0, 0) - centroid, 0.005},
                                        {vec3(side, 0, 0) - centroid, 0.005},
                                        {vec3(side / 2, height, 0) - centroid, 0.005}});
  state::clump_bodies<shape::clump, Rotation, true> bodies;
  const std::uint32_t type = bodies.intern(tri, 0, 2500);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto vector = [&] { return vec3(u(random), u(random), u(random)); };
  for (int b = 0; b < 4096; ++b) {
    bodies.push_back(type, 0.1 * vector(),
                     rotation::quaternion(u(random), u(random), u(random), u(random)).normalized(),
                     vector(), 50 * vector());
    bodies.force.back() = 0.01 * vector();
    bodies.torque.back() = 1e-5 * vector();
  }
  const std::vector<vec3> reference = bodies.element_position;
  const double h = 1.86e-5;  // 0.2 T_R of the LAMMPS comparison scene
  for (auto _ : state) {
    const auto report = state::advance_bodies<Lanes>(bodies, 0.5 * h, h, 0.5 * h, vec3(0, 0, -9.81),
                                                     reference, bodies.all());
    benchmark::DoNotOptimize(report);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(bodies.size()));
}

// Moments of a tri-sphere clump (I_1 = I_2 < I_3) and of an asymmetric body, per unit value.
const vec3 tri(1.0, 1.0, 0.55), asymmetric(1.0, 0.7, 0.45);

}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("turn/splitting/symmetric_top", turn<rotation::splitting>, tri);
  benchmark::RegisterBenchmark("turn/splitting/asymmetric", turn<rotation::splitting>, asymmetric);
  benchmark::RegisterBenchmark("turn/explicit_quaternion", turn<rotation::explicit_quaternion>,
                               asymmetric);
  benchmark::RegisterBenchmark("turn/direction_cosines", turn<rotation::direction_cosines>,
                               asymmetric);
  benchmark::RegisterBenchmark("advance/tri_sphere_clump/splitting", advance<rotation::splitting>);
  benchmark::RegisterBenchmark("advance/tri_sphere_clump/splitting/lanes",
                               advance<rotation::splitting, PEBBLE_HAS_LANES>);
  benchmark::RegisterBenchmark("advance/tri_sphere_clump/explicit_quaternion",
                               advance<rotation::explicit_quaternion>);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
}
