#pragma once
// A run of a simulation with the energy ledger, watching what the ledger tests assert: how far
// the ledger is from the kinetic energy it accounts, and whether a dissipative mechanism ever
// gave energy back.
#include <pebble/pebble.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace pebble::test {

struct ledger_run {
  double largest_work = 0;     ///< the largest |work| of any mechanism, or the initial energy
  double worst_imbalance = 0;  ///< max |E_kin - E_kin,0 - total work| over the steps [J]
  double least_damping = 0;    ///< the smallest normal damping total seen (negative: a gain)
  double least_rolling = 0;    ///< the smallest energy taken by rolling torques
  std::size_t contact_steps = 0;  ///< steps with at least one contact
};

/// One step to start the ledger, then `steps` steps.
template <class Sim>
ledger_run run_with_ledger(Sim& sim, int steps) {
  sim.step();
  const double k0 = sim.ledger_initial_kinetic_energy();
  ledger_run r;
  r.largest_work = k0;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    const energy_ledger& l = sim.ledger();
    for (double w : {l.gravity_work, l.normal_elastic_work, l.normal_damping, l.tangential_work,
                     l.rolling_work})
      r.largest_work = std::max(r.largest_work, std::abs(w));
    const observables o = observe(sim);
    r.worst_imbalance =
        std::max(r.worst_imbalance,
                 std::abs(o.kinetic_translational + o.kinetic_rotational - k0 - l.total_work()));
    r.least_damping = std::min(r.least_damping, l.normal_damping);
    r.least_rolling = std::min(r.least_rolling, -l.rolling_work);
    r.contact_steps += o.particle_contacts + o.wall_contacts > 0;
  }
  return r;
}

}  // namespace pebble::test
