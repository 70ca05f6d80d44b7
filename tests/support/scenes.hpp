#pragma once
// Materials and small scenes shared by the tests.
#include <pebble/pebble.hpp>

#include <support/bundle.hpp>

namespace pebble::test {

/// Glass beads of PHYSICS.md (Zhou et al. 2002) and a rigid wall material.
struct glass_and_wall {
  materials mats;
  material_id glass, steel, rigid;
  explicit glass_and_wall(
      pair_parameters pp = {.restitution = 0.5, .friction = 0.4, .rolling_friction = 0.02},
      pair_parameters pw = {.restitution = 0.5, .friction = 0.4, .rolling_friction = 0.02}) {
    glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
    steel = mats.add({.density = 7800, .young_modulus = 2.1e11, .poisson_ratio = 0.3});
    rigid = mats.add_rigid();
    mats.pair(glass, glass, pp);
    mats.pair(glass, steel, pw);
    mats.pair(glass, rigid, pw);
  }
};

}  // namespace pebble::test
