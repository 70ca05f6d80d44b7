#pragma once
// The free-rotor splitting (Dullweber, Leimkuhler & McLachlan 1997; the rotation part of NO_SQUISH,
// Miller et al. 2002): the kinetic energy T = sum_k L_k^2 / (2 I_k) in the body frame is split
// into its three terms, each of which rotates the body exactly about one principal axis at fixed
// space-frame L. Composed symmetrically, x(h/2) y(h/2) z(h) y(h/2) x(h/2), the orientation update
// is second order, symplectic, keeps |q| = 1 (every factor is a rotation) and conserves the
// space-frame angular momentum exactly.
//
// A symmetric top (two equal principal moments I_t, the third I_s about the symmetry axis e)
// needs no splitting: T = |L|^2 / (2 I_t) + (1/I_s - 1/I_t) L_e^2 / 2, whose two flows commute
// (|L| is kept by every rotation at fixed L, L_e by both), is solved exactly by a turn about
// the space-frame L by |L| h / I_t and a turn about e by (1/I_s - 1/I_t) L_e h (Landau &
// Lifshitz, Mechanics, sections 33 and 35). The axis of an axisymmetric clump turns by the
// first alone; a general clump whose moments are equal in pairs (shape::clump makes moments
// that agree within its integration error equal) turns by both, cheaper than the five turns.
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
  /// cosine: the product of unnormalised factors is normalised once, by one reciprocal square
  /// root. A symmetric top takes its exact two turns instead (drift_lanes).
  static quaternion drift(const quaternion& q, const vec3& momentum, const vec3& inverse_principal,
                          double h) noexcept {
    return one_lane(q, momentum, inverse_principal, h);
  }

  /// The same for `Lanes` bodies at once, in place: the exact turns when every one of them is a
  /// symmetric top, the five sub-rotations otherwise.
  template <int Lanes>
  static void drift_lanes(quaternion* q, const vec3* momentum, const vec3* inverse_principal,
                          double h) noexcept {
    bool symmetric = true;
    for (int l = 0; l < Lanes; ++l) symmetric = symmetric && is_symmetric_top(inverse_principal[l]);
    if (symmetric)
      symmetric_top_lanes<Lanes>(q, momentum, inverse_principal, h);
    else
      split_lanes<Lanes>(q, momentum, inverse_principal, h);
  }

  /// Two principal moments equal (exactly: shape::clump equalises those within its error).
  static bool is_symmetric_top(const vec3& inverse_principal) noexcept {
    const vec3& i = inverse_principal;
    return i.x() == i.y() || i.y() == i.z() || i.x() == i.z();
  }

 private:
  /// tan(x) / x from x^2: below x = 0.01 (a turn of 0.02 rad, beyond any usual DEM step) its
  /// series to x^6 equals it to round-off, without the call into libm.
  template <class T>
  static T tangent_ratio(const T& x2) noexcept {
    return 1 + x2 * (1.0 / 3 + x2 * (2.0 / 15 + x2 * (17.0 / 315)));
  }
  static constexpr double series_limit2 = 1e-4;  // x^2 below which tangent_ratio holds

  /// Writes the lanes' quaternions back, normalised (one reciprocal square root each).
  template <class Lane>
  static void store_normalised(quaternion* q, const Lane& w, const Lane (&v)[3]) noexcept {
    const Lane scale = (w.square() + v[0].square() + v[1].square() + v[2].square()).rsqrt();
    for (int l = 0; l < w.size(); ++l)
      q[l] =
          quaternion(w[l] * scale[l], v[0][l] * scale[l], v[1][l] * scale[l], v[2][l] * scale[l]);
  }

  /// q <- (1, c L) q (1, p), normalised: the turn about the space-frame L by |L| h / I_t
  /// (c |L| = tan of half of it) and the turn about the symmetry axis e by
  /// (1/I_s - 1/I_t) L_e h (p = tan of half of it times e, zero for a spherical top).
  template <int Lanes>
  static void symmetric_top_lanes(quaternion* q, const vec3* momentum,
                                  const vec3* inverse_principal, double h) noexcept {
    using lane = Eigen::Array<double, Lanes, 1>;
    lane w, v[3], m[3], p[3], half_rate;  // half_rate = h / (2 I_t)
    for (int l = 0; l < Lanes; ++l) {
      const vec3& inv = inverse_principal[l];
      // 1/I_t is the moment that appears twice; e is the axis where inv differs from it.
      const double transverse = inv.x() == inv.y() || inv.x() == inv.z() ? inv.x() : inv.y();
      const vec3 body = q[l].conjugate() * momentum[l];
      half_rate[l] = 0.5 * h * transverse;
      w[l] = q[l].w();
      for (int k = 0; k < 3; ++k) {
        v[k][l] = q[l].vec()[k];
        m[k][l] = momentum[l][k];
        p[k][l] = 0.5 * h * (inv[k] - transverse) * body[k];
      }
    }
    const lane x2 = half_rate.square() * (m[0].square() + m[1].square() + m[2].square());
    const lane p2 = p[0].square() + p[1].square() + p[2].square();
    lane c;
    if (x2.max(p2).maxCoeff() < series_limit2) {
      c = half_rate * tangent_ratio(x2);
      const lane ratio = tangent_ratio(p2);
      for (auto& pk : p) pk *= ratio;
    } else {
      for (int l = 0; l < Lanes; ++l) {
        const double length = std::sqrt(x2[l]) / half_rate[l];
        c[l] = length > 0 ? std::tan(std::sqrt(x2[l])) / length : 0.0;
        for (auto& pk : p) pk[l] = std::tan(pk[l]);
      }
    }
    // (1, c m) (w, v) = (w - c m . v, v + c w m + c m x v).
    lane cm[3];
    for (int k = 0; k < 3; ++k) cm[k] = c * m[k];
    const lane w1 = w - (cm[0] * v[0] + cm[1] * v[1] + cm[2] * v[2]);
    lane v1[3];
    for (int k = 0; k < 3; ++k) {
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      v1[k] = v[k] + w * cm[k] + (cm[a] * v[b] - cm[b] * v[a]);
    }
    // (w1, v1) (1, p) = (w1 - v1 . p, v1 + w1 p + v1 x p).
    const lane w2 = w1 - (v1[0] * p[0] + v1[1] * p[1] + v1[2] * p[2]);
    lane v2[3];
    for (int k = 0; k < 3; ++k) {
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      v2[k] = v1[k] + w1 * p[k] + (v1[a] * p[b] - v1[b] * p[a]);
    }
    store_normalised(q, w2, v2);
  }

  template <int Lanes>
  static void split_lanes(quaternion* q, const vec3* momentum, const vec3* inverse_principal,
                          double h) noexcept {
    // The lanes are arrays, one entry per body, so that the chains of dependent operations of
    // independent bodies sit side by side (and pair up in vector registers).
    using lane = Eigen::Array<double, Lanes, 1>;
    lane w, v[3], body[3], inverse[3];
    for (int l = 0; l < Lanes; ++l) {
      const vec3 b = q[l].conjugate() * momentum[l];  // L in the body frame
      w[l] = q[l].w();
      for (int k = 0; k < 3; ++k) {
        v[k][l] = q[l].vec()[k];
        body[k][l] = b[k];
        inverse[k][l] = inverse_principal[l][k];
      }
    }
    const auto turn = [&]<int k>(double t) {
      constexpr int a = (k + 1) % 3, b = (k + 2) % 3;
      const lane x = (0.5 * t) * body[k] * inverse[k];
      const lane u = x * (1 + x * x * (1.0 / 3));
      // q <- q (1, u e_k) = (w - u v_k, v + u (w e_k + v x e_k)); v x e_k: v_b at a, -v_a at b.
      // w_next, va, la and lb not const: core/lanes.hpp, "Locals that are not const".
      lane w_next = w - u * v[k], va = v[a];
      v[k] += u * w;
      v[a] += u * v[b];
      v[b] -= u * va;
      w = w_next;
      // L in the body frame turns by the inverse rotation, cos = (1 - u^2)/(1 + u^2),
      // sin = 2u/(1 + u^2), in the plane of the other two axes.
      const lane u2 = u * u, d = (1 + u2).inverse();
      const lane c = (1 - u2) * d, s = 2 * u * d;
      lane la = body[a], lb = body[b];
      body[a] = c * la + s * lb;
      body[b] = c * lb - s * la;
    };
    turn.template operator()<0>(h / 2);
    turn.template operator()<1>(h / 2);
    turn.template operator()<2>(h);
    turn.template operator()<1>(h / 2);
    turn.template operator()<0>(h / 2);
    store_normalised(q, w, v);
  }

  /// One body through the lane form of its update.
  template <class Orientation, class Inverse>
  static Orientation one_lane(Orientation state, const vec3& momentum, const Inverse& inv,
                              double h) noexcept {
    drift_lanes<1>(&state, &momentum, &inv, h);
    return state;
  }
};

}  // namespace pebble::integrate::rotation
