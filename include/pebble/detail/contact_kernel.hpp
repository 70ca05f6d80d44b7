#pragma once
// The arithmetic shared by element-element and element-wall contacts: from the contact frame and
// the relative motion to the loads, through the chosen contact law and rolling model.
#include <pebble/contact/geometry.hpp>
#include <pebble/core/contact_history.hpp>
#include <pebble/core/pair_table.hpp>
#include <pebble/rolling/geometry.hpp>

namespace pebble::detail {

struct contact_frame {
  vec3 normal;             ///< from i towards j
  double overlap;          ///< delta > 0
  vec3 relative_velocity;  ///< velocity of i's material point at the contact relative to j's
  /// The same relative velocity during the last drift, the one that moved the positions (read
  /// only by schemes whose velocities at an evaluation differ from it)
  vec3 drift_velocity;
  double effective_radius;  ///< R*
  double effective_mass;    ///< m*
  vec3 angular_velocity_i;
  vec3 angular_velocity_j;
  /// The angular velocities during the last drift (read as drift_velocity is)
  vec3 drift_angular_velocity_i;
  vec3 drift_angular_velocity_j;
  /// rolling::geometry::shared_inverse_inertia, set only for rolling models that read it
  double shared_inverse_inertia;
  /// Centre-to-contact distances, set only for rolling models that read them
  double arm_length_i;
  double arm_length_j;
};

/// The time step, and the step by which the contact histories advance: equal in a step, zero
/// when the loads of the current state are only looked at.
struct load_step {
  double time_step;
  double history_step;
};

struct contact_loads {
  contact::force law;       ///< what the contact law returned
  vec3 force_on_i;          ///< -F_n n + F_t
  rolling::torque rolling;  ///< zero when the model is inactive
};

/// What the contact law sees of a frame: the relative velocity split along the normal and
/// across it, and the tangential spring's increment, the sliding since the last evaluation: the
/// tangential part of the drift velocity times the history step, so that a spring follows the
/// positions as the integrator moved them (with SeparateDrift false the evaluation's own
/// velocities are those that moved the positions).
template <bool SeparateDrift>
inline contact::geometry geometry_of(const contact_frame& f, double history_step) noexcept {
  const double normal_speed = f.relative_velocity.dot(f.normal);
  const vec3 tangential_velocity = f.relative_velocity - normal_speed * f.normal;
  vec3 sliding;
  if constexpr (SeparateDrift)
    sliding = history_step * tangential_part(f.drift_velocity, f.normal);
  else
    sliding = history_step * tangential_velocity;
  return {f.normal, f.overlap,          normal_speed,    tangential_velocity,
          sliding,  f.effective_radius, f.effective_mass};
}

/// The loads of one contact; its histories advance by step.history_step.
template <bool SeparateDrift, class Contact, class Rolling>
inline contact_loads resolve_contact(const Contact& law, const Rolling& rolling_model,
                                     const contact_frame& f,
                                     const pair_constants<Contact, Rolling>& p,
                                     contact_history<Contact, Rolling>& history,
                                     load_step step) noexcept {
  const contact::geometry g = geometry_of<SeparateDrift>(f, step.history_step);
  contact_loads loads;
  loads.law = law.evaluate(g, p.contact, history.contact, step.time_step);
  loads.force_on_i = loads.law.tangential - loads.law.normal * f.normal;
  if constexpr (Rolling::active) {
    const rolling::geometry rg{f.normal,
                               f.angular_velocity_i,
                               f.angular_velocity_j,
                               loads.law.normal,
                               f.effective_radius,
                               f.shared_inverse_inertia,
                               SeparateDrift ? f.drift_angular_velocity_i : f.angular_velocity_i,
                               SeparateDrift ? f.drift_angular_velocity_j : f.angular_velocity_j,
                               step.time_step,
                               step.history_step,
                               f.arm_length_i,
                               f.arm_length_j};
    loads.rolling = rolling_model.evaluate(rg, p.rolling, history.rolling);
  }
  return loads;
}

}  // namespace pebble::detail
