#pragma once
// Umbrella header for multi-element particles: everything of pebble/pebble.hpp, and the
// axisymmetric (Favier) and general clump shapes, their body store, the rotation schemes, the
// shape generators and clump files (docs/physics/clumps.md).
#include <pebble/integrate/rotation/direction_cosines.hpp>
#include <pebble/integrate/rotation/explicit_quaternion.hpp>
#include <pebble/integrate/rotation/splitting.hpp>
#include <pebble/io/clump_file.hpp>
#include <pebble/pebble.hpp>
#include <pebble/shape/axisymmetric_clump.hpp>
#include <pebble/shape/clump.hpp>
#include <pebble/shape/generate/equal_spheres.hpp>
#include <pebble/shape/generate/profile.hpp>
#include <pebble/shape/generate/sand.hpp>
#include <pebble/state/clump_bodies.hpp>
#include <pebble/state/clump_lanes.hpp>
