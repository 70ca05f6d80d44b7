#pragma once
// The free-rotor splitting (Dullweber, Leimkuhler & McLachlan 1997; the rotation part of NO_SQUISH,
// Miller et al. 2002): the kinetic energy T = sum_k L_k^2 / (2 I_k) in the body frame is split
// into its three terms, each of which rotates the body exactly about one principal axis at fixed
// space-frame L. Composed symmetrically, x(h/2) y(h/2) z(h) y(h/2) x(h/2), the orientation update
// is second order, symplectic, keeps |q| = 1 (every factor is a rotation) and conserves the
// space-frame angular momentum exactly. For an axisymmetric body the split is exact: the axis
// precesses about L at the rate |L| / I_t (one exact rotation per step).
#include <pebble/integrate/rotation/inertia.hpp>

#include <cmath>
#include <string_view>

namespace pebble::integrate::rotation {

struct splitting {
  static constexpr std::string_view name = "splitting";
  static constexpr int order = 2;

  /// Rotates the axis about L by |L| h / I_t (exact for the torque-free symmetric top).
  static vec3 drift(const vec3& axis, const vec3& momentum, const axial_inverse_inertia& inv,
                    double h) noexcept {
    return one_lane(axis, momentum, inv, h);
  }

  /// The same for `Lanes` axes at once, in place (independent square roots overlap).
  template <int Lanes>
  static void drift_lanes(vec3* axis, const vec3* momentum, const axial_inverse_inertia* inv,
                          double h) noexcept {
    for (int l = 0; l < Lanes; ++l) {
      // Rodrigues: a cos + (k x a) sin + k (k . a)(1 - cos), k = L / |L| (k = 0 when L = 0).
      const double length = momentum[l].norm();
      const vec3 k = momentum[l] * (length > 0 ? 1 / length : 0.0);
      double c, s;
      cos_sin(length * inv[l].transverse * h, c, s);
      const vec3& a = axis[l];
      axis[l] = (c * a + s * k.cross(a) + (1 - c) * k.dot(a) * k).normalized();
    }
  }

  /// cos and sin of a turn. Below 0.02 rad (beyond any usual DEM step) their Taylor series to
  /// the ninth power equal them to round-off, without the calls into libm.
  static void cos_sin(double angle, double& c, double& s) noexcept {
    if (std::abs(angle) < 0.02) {
      const double a2 = angle * angle;
      c = 1 - a2 / 2 * (1 - a2 / 12 * (1 - a2 / 30 * (1 - a2 / 56)));
      s = angle * (1 - a2 / 6 * (1 - a2 / 20 * (1 - a2 / 42 * (1 - a2 / 72))));
    } else {
      c = std::cos(angle);
      s = std::sin(angle);
    }
  }

  /// Each sub-rotation by phi = t L_k / I_k is the rotation of the quaternion (1, u e_k) with
  /// u = x (1 + x^2/3), x = phi/2, the start of the series of tan(phi/2): its angle 2 atan(u)
  /// differs from phi by O(phi^5). It is the exact flow of a sub-Hamiltonian G(L_k) with
  /// G' = angle / t, so the scheme stays symplectic, time-reversible and exact in L. No sine or
  /// cosine, and one square root: the product of unnormalised factors is normalised once.
  static quaternion drift(const quaternion& q, const vec3& momentum, const vec3& inverse_principal,
                          double h) noexcept {
    return one_lane(q, momentum, inverse_principal, h);
  }

  /// The same for `Lanes` bodies at once, in place. Each body's five sub-rotations form a chain
  /// of dependent operations; interleaving independent chains hides their latency.
  template <int Lanes>
  static void drift_lanes(quaternion* q, const vec3* momentum, const vec3* inverse_principal,
                          double h) noexcept {
    double w[Lanes], v[Lanes][3], body[Lanes][3];
    for (int l = 0; l < Lanes; ++l) {
      const vec3 b = q[l].conjugate() * momentum[l];  // L in the body frame
      w[l] = q[l].w();
      v[l][0] = q[l].x();
      v[l][1] = q[l].y();
      v[l][2] = q[l].z();
      for (int k = 0; k < 3; ++k) body[l][k] = b[k];
    }
    const auto turn = [&]<int k>(double t) {
      constexpr int a = (k + 1) % 3, b = (k + 2) % 3;
      for (int l = 0; l < Lanes; ++l) {
        const double x = 0.5 * t * body[l][k] * inverse_principal[l][k];
        const double u = x * (1 + x * x * (1.0 / 3));
        // q <- q (1, u e_k) = (w - u v_k, v + u (w e_k + v x e_k)); v x e_k: v_b at a, -v_a at b.
        const double w_next = w[l] - u * v[l][k], va = v[l][a];
        v[l][k] += u * w[l];
        v[l][a] += u * v[l][b];
        v[l][b] -= u * va;
        w[l] = w_next;
        // L in the body frame turns by the inverse rotation, cos = (1 - u^2)/(1 + u^2),
        // sin = 2u/(1 + u^2), in the plane of the other two axes. For |u| < 0.01 (a turn of
        // 0.02 rad per step, beyond any usual DEM step) the alternating series to u^8 is
        // 1/(1 + u^2) to round-off, without the division's latency.
        const double u2 = u * u;
        const double d = u2 < 1e-4 ? 1 - u2 * (1 - u2 * (1 - u2 * (1 - u2))) : 1 / (1 + u2);
        const double c = (1 - u2) * d, s = 2 * u * d;
        const double la = body[l][a], lb = body[l][b];
        body[l][a] = c * la + s * lb;
        body[l][b] = c * lb - s * la;
      }
    };
    turn.template operator()<0>(h / 2);
    turn.template operator()<1>(h / 2);
    turn.template operator()<2>(h);
    turn.template operator()<1>(h / 2);
    turn.template operator()<0>(h / 2);
    for (int l = 0; l < Lanes; ++l) q[l] = quaternion(w[l], v[l][0], v[l][1], v[l][2]).normalized();
  }

 private:
  /// One body through the lane form of its update.
  template <class Orientation, class Inverse>
  static Orientation one_lane(Orientation state, const vec3& momentum, const Inverse& inv,
                              double h) noexcept {
    drift_lanes<1>(&state, &momentum, &inv, h);
    return state;
  }
};

}  // namespace pebble::integrate::rotation
