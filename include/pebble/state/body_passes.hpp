#pragma once
// The body passes an integrator's moves call (simulation/system.hpp): in lanes where the bodies
// have such passes and the bundle asks for them (vector_contacts), else the bodies' own. The
// spheres' are in state/sphere_lanes.hpp, the clumps' in state/clump_lanes.hpp (included with
// pebble/clumps.hpp); either is found by the bodies' type.
#include <pebble/core/index_range.hpp>
#include <pebble/core/lanes.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/state/sphere_lanes.hpp>

#include <vector>

namespace pebble::state {

/// The fused kick-drift-kick pass over r (Bodies::advance).
template <bool Lanes, class Bodies>
auto advance_bodies(Bodies& bodies, double before, double drift_time, double after,
                    const vec3& gravity, const std::vector<vec3>& reference,
                    index_range r) noexcept {
#if PEBBLE_HAS_LANES
  if constexpr (Lanes && requires {
                  advance_in_lanes(bodies, before, drift_time, after, gravity, reference, r);
                })
    return advance_in_lanes(bodies, before, drift_time, after, gravity, reference, r);
  else
#endif
    return bodies.advance(before, drift_time, after, gravity, reference, r);
}
/// The kick correction with the new loads over r (Bodies::kick_correction).
template <bool Lanes, class Bodies>
void correct_kick(Bodies& bodies, double h, index_range r) noexcept {
#if PEBBLE_HAS_LANES
  if constexpr (Lanes && requires { kick_correction_in_lanes(bodies, h, r); })
    kick_correction_in_lanes(bodies, h, r);
  else
#endif
    bodies.kick_correction(h, r);
}

/// correct_kick(correction) and then advance_bodies over r, as one pass where the bodies have
/// one (correct_and_advance, in lanes or not: each body's state is read once), else as the two
/// passes in one task. Either way each body receives the operations of the two passes in their
/// order, so the result is theirs to the bit (simulation/system.hpp, deferred corrections).
template <bool Lanes, class Bodies>
auto correct_and_advance_bodies(Bodies& bodies, double correction, double before, double drift_time,
                                double after, const vec3& gravity,
                                const std::vector<vec3>& reference, index_range r) noexcept {
#if PEBBLE_HAS_LANES
  if constexpr (Lanes && requires {
                  correct_and_advance_in_lanes<true>(bodies, correction, before, drift_time, after,
                                                     gravity, reference, r);
                }) {
    return correct_and_advance_in_lanes<true>(bodies, correction, before, drift_time, after,
                                              gravity, reference, r);
  } else
#endif
      if constexpr (!Lanes && requires {
                      bodies.template correct_and_advance<true>(correction, before, drift_time,
                                                                after, gravity, reference, r);
                    }) {
    return bodies.template correct_and_advance<true>(correction, before, drift_time, after, gravity,
                                                     reference, r);
  } else {
    correct_kick<Lanes>(bodies, correction, r);
    return advance_bodies<Lanes>(bodies, before, drift_time, after, gravity, reference, r);
  }
}

}  // namespace pebble::state
