#pragma once
// The arithmetic shared by element-element and element-wall contacts: from the contact frame and
// the relative motion to the loads, through the chosen contact law and rolling model. Written over
// the number type T (core/lanes.hpp): one contact in the scalar path, a batch of them in lanes.
#include <pebble/contact/geometry.hpp>
#include <pebble/core/contact_history.hpp>
#include <pebble/core/pair_table.hpp>
#include <pebble/rolling/geometry.hpp>

namespace pebble::detail {

template <class T>
struct basic_contact_frame {
  vec3_of<T> normal;             ///< from i towards j
  T overlap;                     ///< delta > 0
  vec3_of<T> relative_velocity;  ///< velocity of i's material point at the contact relative to j's
  /// The same relative velocity during the last drift, the one that moved the positions (read
  /// only by schemes whose velocities at an evaluation differ from it)
  vec3_of<T> drift_velocity;
  T effective_radius;  ///< R*
  T effective_mass;    ///< m*
  vec3_of<T> angular_velocity_i;
  vec3_of<T> angular_velocity_j;
  /// The angular velocities during the last drift (read as drift_velocity is)
  vec3_of<T> drift_angular_velocity_i;
  vec3_of<T> drift_angular_velocity_j;
  /// rolling::geometry::shared_inverse_inertia, set only for rolling models that read it
  T shared_inverse_inertia;
  /// Centre-to-contact distances, set only for rolling models that read them
  T arm_length_i;
  T arm_length_j;
};
using contact_frame = basic_contact_frame<double>;

/// The time step, and the step by which the contact histories advance: equal in a step, zero
/// when the loads of the current state are only looked at.
struct load_step {
  double time_step;
  double history_step;
};

template <class T>
struct basic_contact_loads {
  contact::basic_force<T> law;       ///< what the contact law returned
  vec3_of<T> force_on_i;             ///< -F_n n + F_t
  rolling::basic_torque<T> rolling;  ///< zero when the model is inactive
};
using contact_loads = basic_contact_loads<double>;

/// What the contact law sees of a frame: the relative velocity split along the normal and
/// across it, and the tangential spring's increment, the sliding since the last evaluation: the
/// tangential part of the drift velocity times the history step, so that a spring follows the
/// positions as the integrator moved them (with SeparateDrift false the evaluation's own
/// velocities are those that moved the positions).
template <bool SeparateDrift, class T>
contact::basic_geometry<T> geometry_of(const basic_contact_frame<T>& f,
                                       double history_step) noexcept {
  // Aggregate locals not const: core/lanes.hpp, "Locals that are not const".
  T normal_speed = f.relative_velocity.dot(f.normal);
  vec3_of<T> tangential_velocity = f.relative_velocity - normal_speed * f.normal;
  vec3_of<T> sliding;
  if constexpr (SeparateDrift)
    sliding = history_step * tangential_part(f.drift_velocity, f.normal);
  else
    sliding = history_step * tangential_velocity;
  return {f.normal, f.overlap,          normal_speed,    tangential_velocity,
          sliding,  f.effective_radius, f.effective_mass};
}

/// The loads of one contact (or of one per lane); its histories advance by step.history_step.
template <bool SeparateDrift, class Contact, class Rolling, class T, class History>
inline basic_contact_loads<T> resolve_contact(const Contact& law, const Rolling& rolling_model,
                                              const basic_contact_frame<T>& f,
                                              const pair_constants<Contact, Rolling>& p,
                                              History& history, load_step step) noexcept {
  contact::basic_geometry<T> g = geometry_of<SeparateDrift>(f, step.history_step);
  basic_contact_loads<T> loads;
  loads.law = law.evaluate(g, p.contact, history.contact, step.time_step);
  loads.force_on_i = loads.law.tangential - loads.law.normal * f.normal;
  if constexpr (Rolling::active) {
    const rolling::basic_geometry<T> rg{
        f.normal,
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
