#pragma once
// A policy bundle: derive from pebble::defaults and replace what the scene needs.
//
//   struct glass_beads : pebble::defaults {
//     using contact = pebble::contact::hertz_mindlin;
//     using rolling = pebble::rolling::rvd;
//     using walls   = pebble::walls<pebble::wall::plane>;
//   };
#include <pebble/contact/hertz_mindlin.hpp>
#include <pebble/integrate/velocity_verlet.hpp>
#include <pebble/rolling/none.hpp>
#include <pebble/shape/sphere.hpp>

namespace pebble::integrate::rotation {
struct splitting;  // integrate/rotation/splitting.hpp; only clump simulators need its definition
}  // namespace pebble::integrate::rotation

namespace pebble {

/// The wall kinds a simulation supports; kinds not listed have no storage and no loops.
template <class... Kinds>
struct walls {};

struct defaults {
  using contact = ::pebble::contact::hertz_mindlin;
  using rolling = ::pebble::rolling::none;
  using shape = ::pebble::shape::sphere;
  using integrator = ::pebble::integrate::velocity_verlet;
  /// How clumps turn between kicks (ignored by spheres).
  using rotation = ::pebble::integrate::rotation::splitting;
  using walls = ::pebble::walls<>;
  /// Record the work of each force mechanism (costs a pass over the contacts per kick).
  static constexpr bool energy_ledger = false;
  /// Evaluate the element-element contacts a batch at a time, one contact per lane of the
  /// widest double registers the build targets (core/lanes.hpp, simulation/pair_lanes.hpp;
  /// needs xsimd); the bodies also take their fused body passes in lanes (state/body_passes.hpp).
  /// The results are those of the scalar path (docs/benchmarks.md measures both).
  static constexpr bool vector_contacts = false;
};

}  // namespace pebble
