#pragma once
// Which store holds the bodies of a shape. The map is open: each store header specialises
// body_store_for for the shapes it holds (state/sphere_bodies.hpp for spheres,
// state/clump_bodies.hpp for both clump kinds), so the core names no shape but the default.
// The rotation scheme matters only to shapes with an orientation.
#include <pebble/core/vec3.hpp>

namespace pebble::state {

template <class Shape, class Rotation, bool KeepPreviousLoads>
struct body_store_for;

/// Whether a store for Shape is known here (its header is included).
template <class Shape, class Rotation, bool KeepPreviousLoads>
concept HasBodyStore = requires {
  typename body_store_for<Shape, Rotation, KeepPreviousLoads>::type;
};

template <class Shape, class Rotation, bool KeepPreviousLoads>
using body_store = typename body_store_for<Shape, Rotation, KeepPreviousLoads>::type;

/// The orientation a store's bodies carry (simulation::orientation_type), or an empty tag for
/// shapes without one (spheres).
struct no_orientation {};
template <class Bodies>
struct orientation_of {
  using type = no_orientation;
};
template <class Bodies>
requires Bodies::has_orientation struct orientation_of<Bodies> {
  using type = typename Bodies::orientation_type;
};

}  // namespace pebble::state
