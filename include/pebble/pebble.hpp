#pragma once
// Umbrella header: everything a scene of spheres needs. Clump scenes include pebble/clumps.hpp,
// which adds the clump shapes, their store, the rotation schemes, generators and clump files.
#include <pebble/config.hpp>
#include <pebble/contact/hertz_mindlin.hpp>
#include <pebble/contact/hookean.hpp>
#include <pebble/core/materials.hpp>
#include <pebble/core/time_step.hpp>
#include <pebble/integrate/symplectic_euler.hpp>
#include <pebble/integrate/velocity_verlet.hpp>
#include <pebble/io/csv_writer.hpp>
#include <pebble/io/vtk_writer.hpp>
#include <pebble/observe/every.hpp>
#include <pebble/observe/observables.hpp>
#include <pebble/observe/packing.hpp>
#include <pebble/rolling/models.hpp>
#include <pebble/shape/sphere.hpp>
#include <pebble/simulation.hpp>
#include <pebble/wall/cylinder.hpp>
#include <pebble/wall/disc.hpp>
#include <pebble/wall/frustum.hpp>
#include <pebble/wall/plane.hpp>
#include <pebble/wall/polygon.hpp>
#include <pebble/wall/rectangle.hpp>
