#pragma once
// What every rolling model receives and returns, written over the number type T
// (core/lanes.hpp): double for one contact, a batch for one contact per lane.
#include <pebble/core/lanes.hpp>
#include <pebble/core/materials.hpp>

namespace pebble::rolling {

template <class T>
struct basic_geometry {
  vec3_of<T> normal;              ///< unit vector from i towards j
  vec3_of<T> angular_velocity_i;  ///< w_i [rad/s]
  vec3_of<T> angular_velocity_j;  ///< w_j, a wall's own rotation for a wall contact [rad/s]
  T normal_force;                 ///< F_n >= 0 after the clamp [N]
  T effective_radius;             ///< R* of the element spheres [m]
  /// How fast this contact's torque may be taken to change the spin it brakes, its bodies'
  /// other contacts counted: 2 max(z_i / I_i, z_j / I_j), z_i / I_i for a wall, z a body's
  /// contact candidates and I its moment of inertia about the rolling axis
  /// (simulation/rolling_shares.hpp). For one contact between two equal bodies it is
  /// 1/I_i + 1/I_j. Filled only for models that declare
  /// `static constexpr bool uses_contact_counts = true` [1/(kg m^2)].
  T shared_inverse_inertia;
  /// w_i and w_j during the last drift, the ones that turned the bodies: a history that
  /// accumulates a rotation advances with these, times history_step [rad/s].
  vec3_of<T> drift_angular_velocity_i;
  vec3_of<T> drift_angular_velocity_j;
  double time_step;  ///< dt [s]
  /// The time by which per-contact histories advance in this evaluation: dt in a step, zero
  /// when the loads of the current state are only looked at [s].
  double history_step;
  /// Distances from each body's centre of mass to the contact point [m] (0 for a wall), filled
  /// only for models that declare `static constexpr bool uses_arm_lengths = true`.
  T arm_length_i;
  T arm_length_j;
};
using geometry = basic_geometry<double>;

template <class T>
struct basic_torque {
  vec3_of<T> on_i = vec3_of<T>::Zero();  ///< [N m]
  vec3_of<T> on_j = vec3_of<T>::Zero();  ///< [N m]
};
using torque = basic_torque<double>;

/// Tangential part of the relative angular velocity, w_rt = (w_i - w_j) - ((w_i - w_j) . n) n.
template <class T>
vec3_of<T> relative_rolling_velocity(const basic_geometry<T>& g) noexcept {
  return tangential_part(vec3_of<T>(g.angular_velocity_i - g.angular_velocity_j), g.normal);
}

/// The pair constants of a model whose only one is the pair's rolling friction: mu_r, or the
/// length eta that stands for mu_r R.
struct friction_coefficients {
  double rolling_friction = 0;  ///< mu_r, in the model's unit (docs/physics/rolling.md)
  double rolling_length = 0;    ///< eta [m]

  static friction_coefficients of(const resolved_material&, const resolved_material&,
                                  const pair_parameters& p) noexcept {
    return {p.rolling_friction, p.rolling_friction_length};
  }
  /// The torque's lever for radius R: mu_r R, or eta (one of the two is zero).
  template <class T>
  T lever(const T& radius) const noexcept {
    return rolling_friction * radius + rolling_length;
  }
};

/// Whether a model's torques on i and j are equal and opposite, so that a pair conserves
/// angular momentum; a model that does not declares `conserves_angular_momentum = false`.
template <class Model>
constexpr bool conserves_angular_momentum = !requires {
  requires !Model::conserves_angular_momentum;
};

/// Whether a rolling model reads geometry::arm_length_i and _j.
template <class Model>
constexpr bool uses_arm_lengths = requires {
  requires Model::uses_arm_lengths;
};

/// Whether a rolling model reads geometry::shared_inverse_inertia.
template <class Model>
constexpr bool uses_contact_counts = requires {
  requires Model::uses_contact_counts;
};

/// Tangential part of the relative angular velocity during the last drift: what a rolling
/// rotation accumulates, times history_step.
template <class T>
vec3_of<T> relative_rolling_drift(const basic_geometry<T>& g) noexcept {
  return tangential_part(vec3_of<T>(g.drift_angular_velocity_i - g.drift_angular_velocity_j),
                         g.normal);
}

/// |tau| / |w| for a torque of magnitude `magnitude` [N m] that opposes a spin w of norm
/// `speed` > 0 [rad/s]. Bounded, it is at most |w| / (2 dt k), k = g.shared_inverse_inertia.
/// For a lone contact, k = 1/I_i + 1/I_j is the rate at which tau changes w, and the bound is
/// half the torque that would stop w in one step: the full amount sits exactly on the stability
/// limit of the velocity Verlet predictor (a period-two chatter of the torque). Shared by the
/// bodies' z contacts, k keeps every body's summed bounded torque below that limit with the same
/// margin (docs/physics/rolling.md). Both branches over |w| from one division.
template <class T>
T opposing_torque_per_speed(const T& magnitude, const T& speed, const basic_geometry<T>& g,
                            bool bounded) noexcept {
  if (!bounded) return magnitude / speed;
  const auto unbounded = g.shared_inverse_inertia <= 0.0;
  if (lane::all(unbounded)) return magnitude / speed;
  const T step_inertia = g.time_step * g.shared_inverse_inertia;
  const T limited = lane::min(T(magnitude * step_inertia), T(0.5 * speed)) / (speed * step_inertia);
  return lane::choose(unbounded, T(magnitude / speed), limited);
}

/// A model without per-contact state.
struct no_history {
  void mirror() noexcept {}
};

}  // namespace pebble::rolling
