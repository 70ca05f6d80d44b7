#pragma once
// The moves an integrator composes a step from (integrate/concept.hpp) on the parts it is given:
// the bodies, the walls, the neighbour tracker (told how far things moved), the work split
// (which shares the body passes out between threads) and the energy ledger. A load evaluation
// is the caller's: `evaluate(history_step)`.
#include <pebble/core/index_range.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/state/body_passes.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace pebble::detail {

template <class Bodies>
double rotational_energy(const Bodies& bodies) noexcept {
  double e = 0;
  for (std::uint32_t i = 0; i < bodies.size(); ++i) e += bodies.rotational_energy(i);
  return e;
}

template <class Bodies>
double kinetic_energy(const Bodies& bodies) noexcept {
  double e = 0;
  for (std::uint32_t i = 0; i < bodies.size(); ++i)
    e += 0.5 * bodies.mass(i) * bodies.velocity[i].squaredNorm() + bodies.rotational_energy(i);
  return e;
}

/// Calls f(bodies, t) on every thread t with an even share of the bodies, after adding the
/// spills of the last contact pass if still pending (simulation/work_split.hpp).
template <class Work, class Bodies, class F>
void for_bodies(Work& work, Bodies& bodies, F&& f) {
  work.for_bodies(static_cast<std::uint32_t>(bodies.size()), bodies.force.data(),
                  bodies.torque.data(), f);
}

/// KeepsPreviousLoads: the integrator predicts velocities and corrects them after the next
/// evaluation (integrate::Integrator::keeps_previous_loads). Lanes: the fused body passes run in
/// lanes where the bodies have such passes (state/body_passes.hpp).
template <bool KeepsPreviousLoads, class Bodies, class Walls, class Tracker, class Work,
          class Ledger, class Evaluate, bool Lanes = false>
struct system {
  Bodies& bodies;
  Walls& walls;
  Tracker& neighbors;
  Work& work;
  Ledger& ledger;
  const vec3& gravity;
  Evaluate evaluate;  ///< evaluate(history_step): the loads of the current state

  /// With defer_corrections a correction is owed to the next move rather than run at once: the
  /// next advance takes it in the same task, and where the bodies have such a pass in the same
  /// pass, each body's state read once (state/body_passes.hpp); any other move, or settle(),
  /// runs it first as a pass of its own. A caller that reads velocities between steps settles.
  bool defer_corrections = false;
  double owed_correction_ = 0;  ///< the half kick correct() deferred to the next move (public
                                ///< only so that the moves stay an aggregate)

  void kick(double h) {
    settle();
    for_bodies(work, bodies, [&](index_range r, unsigned) { bodies.kick(h, gravity, r); });
    ledger.account_kick(bodies, gravity, h);
  }
  void drift(double h) {
    settle();
    const auto turn_and_move = [&] {
      for_bodies(work, bodies, [&](index_range r, unsigned) { bodies.drift(h, r); });
    };
    if constexpr (Ledger::enabled && Bodies::has_orientation) {
      // Turning at fixed L changes the rotational energy only by the scheme's error.
      const double before = rotational_energy(bodies);
      turn_and_move();
      ledger.add_rotation_drift(rotational_energy(bodies) - before);
    } else {
      turn_and_move();
    }
    move_walls(h);
  }
  void predict(double h) requires KeepsPreviousLoads {
    settle();
    for_bodies(work, bodies, [&](index_range r, unsigned) { bodies.kick(h, gravity, r); });
  }
  void advance(double before, double drift_time, double after) {
    if constexpr (Ledger::enabled) {  // the ledger needs the positions of the first kick
      kick(before);
      drift(drift_time);
      if constexpr (KeepsPreviousLoads) predict(after);
    } else {
      const auto& reference = neighbors.reference_positions();
      const double correction = std::exchange(owed_correction_, 0.0);
      for_bodies(work, bodies, [&](index_range r, unsigned t) {
        work.share(t).report = advance_share(correction, before, drift_time, after, reference, r);
      });
      typename Bodies::advance_report moved;
      for (const auto& share : work.shares()) moved.merge(share.report);
      neighbors.measured(moved);
      move_walls(drift_time);
    }
  }
  /// The walls follow their motion over h; the tracker learns how far they may have gone.
  void move_walls(double h) {
    neighbors.walls_moved(
        walls.advance(h, [&](const vec3& pivot) { return neighbors.reach_from(pivot); }));
  }
  /// Loads at the current state; the contact histories advance by history_step (the time
  /// since the last evaluation, over which the last drift moved the positions).
  void evaluate_loads(double history_step) {
    settle();
    evaluate(history_step);
  }
  void correct(double h) requires KeepsPreviousLoads {
    if constexpr (!Ledger::enabled) {  // the ledger records each kick as it is taken
      if (defer_corrections) {
        owed_correction_ = h;
        return;
      }
    }
    run_correction(h);
  }
  /// Runs the correction still owed, if any.
  void settle() {
    if constexpr (KeepsPreviousLoads)
      if (owed_correction_ != 0) run_correction(std::exchange(owed_correction_, 0.0));
  }

 private:
  void run_correction(double h) requires KeepsPreviousLoads {
    for_bodies(work, bodies,
               [&](index_range r, unsigned) { state::correct_kick<Lanes>(bodies, h, r); });
    ledger.account_kick(bodies, gravity, h);
  }
  /// The fused pass over a share r, taking first the correction owed, if any (not zero).
  typename Bodies::advance_report advance_share(double correction, double before, double drift_time,
                                                double after, const std::vector<vec3>& reference,
                                                index_range r) noexcept {
    if constexpr (KeepsPreviousLoads)
      if (correction != 0)
        return state::correct_and_advance_bodies<Lanes>(bodies, correction, before, drift_time,
                                                        after, gravity, reference, r);
    return state::advance_bodies<Lanes>(bodies, before, drift_time, after, gravity, reference, r);
  }
};

}  // namespace pebble::detail
