#pragma once
// Exact mass properties of a union of spheres whose centres lie on one axis
// (docs/physics/clumps.md, "Mass properties"): the cross-section radius is rho(z) = max_s
// sqrt(r_s^2 - (z - z_s)^2), so rho^2 = -z^2 + max_s (2 z_s z + r_s^2 - z_s^2) is a parabola on
// each interval where one sphere is outermost. Splitting the axis at every end of a sphere and
// every crossing of two spheres' profiles and integrating the polynomials exactly on each piece
// gives
//   V = int pi rho^2 dz,  I_a = int pi/2 rho^4 dz,  I_t = int (pi/4 rho^4 + pi rho^2 (z - zc)^2) dz
// (per unit density) with no discretisation error.
#include <pebble/shape/element.hpp>
#include <pebble/shape/summed_spheres.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

namespace pebble::shape::detail {

struct axial_mass {
  double volume = 0;              ///< m^3
  double centroid = 0;            ///< offset of the centroid along the axis [m]
  double axial_inertia = 0;       ///< I_a / density about the axis [m^5]
  double transverse_inertia = 0;  ///< I_t / density about an axis through the centroid [m^5]
};

/// Moments of rho^2 = a0 + a1 z + a2 z^2 over [lo, hi]: int rho^2, int rho^2 z, int rho^2 z^2,
/// int rho^4, accumulated into m.
struct axial_moments {
  double m0 = 0, m1 = 0, m2 = 0, q = 0;
};

inline void add_piece(axial_moments& m, double a0, double a1, double a2, double lo, double hi) {
  // Antiderivatives of monomials: int z^k = z^(k+1)/(k+1).
  const auto power = [&](int k) { return (std::pow(hi, k + 1) - std::pow(lo, k + 1)) / (k + 1); };
  const double p0 = power(0), p1 = power(1), p2 = power(2), p3 = power(3), p4 = power(4);
  m.m0 += a0 * p0 + a1 * p1 + a2 * p2;
  m.m1 += a0 * p1 + a1 * p2 + a2 * p3;
  m.m2 += a0 * p2 + a1 * p3 + a2 * p4;
  // (a0 + a1 z + a2 z^2)^2 = a0^2 + 2 a0 a1 z + (a1^2 + 2 a0 a2) z^2 + 2 a1 a2 z^3 + a2^2 z^4
  m.q += a0 * a0 * p0 + 2 * a0 * a1 * p1 + (a1 * a1 + 2 * a0 * a2) * p2 + 2 * a1 * a2 * p3 +
         a2 * a2 * p4;
}

/// The exact union, or nothing when the elements leave a gap of positive length along the axis
/// (gap_at receives a point of the gap).
inline std::optional<axial_mass> exact_axial_union(const std::vector<axial_element>& elements,
                                                   double* gap_at = nullptr) {
  // Work relative to the middle of the extent, so that the polynomial moments do not cancel.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& e : elements) {
    lo = std::min(lo, e.offset - e.radius);
    hi = std::max(hi, e.offset + e.radius);
  }
  const double origin = 0.5 * (lo + hi);
  std::vector<double> cuts;
  for (const auto& e : elements) {
    cuts.push_back(e.offset - e.radius - origin);
    cuts.push_back(e.offset + e.radius - origin);
  }
  for (std::size_t a = 0; a < elements.size(); ++a)
    for (std::size_t b = a + 1; b < elements.size(); ++b) {
      const double za = elements[a].offset - origin, zb = elements[b].offset - origin;
      if (za == zb) continue;
      // 2 za z + ra^2 - za^2 = 2 zb z + rb^2 - zb^2
      const double ca = elements[a].radius * elements[a].radius - za * za;
      const double cb = elements[b].radius * elements[b].radius - zb * zb;
      cuts.push_back((cb - ca) / (2 * (za - zb)));
    }
  std::sort(cuts.begin(), cuts.end());
  axial_moments m;
  const double first = lo - origin, last = hi - origin;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double a = std::max(cuts[k], first), b = std::min(cuts[k + 1], last);
    if (!(b > a)) continue;
    const double mid = 0.5 * (a + b);
    // The outermost sphere on this piece: largest rho^2 at the middle.
    double best = -std::numeric_limits<double>::infinity();
    std::size_t outer = 0;
    for (std::size_t s = 0; s < elements.size(); ++s) {
      const double u = mid - (elements[s].offset - origin);
      const double rho2 = elements[s].radius * elements[s].radius - u * u;
      if (rho2 > best) {
        best = rho2;
        outer = s;
      }
    }
    if (best <= 0) {
      // Touching spheres meet in a point; round-off may leave a sliver around it.
      if (b - a <= 1e-9 * (last - first)) continue;
      if (gap_at) *gap_at = mid + origin;
      return std::nullopt;
    }
    const double zs = elements[outer].offset - origin, r = elements[outer].radius;
    add_piece(m, r * r - zs * zs, 2 * zs, -1, a, b);
  }
  constexpr double pi = std::numbers::pi;
  axial_mass out;
  out.volume = pi * m.m0;
  const double zc = m.m1 / m.m0;
  out.centroid = zc + origin;
  out.axial_inertia = pi / 2 * m.q;
  out.transverse_inertia = pi / 4 * m.q + pi * (m.m2 - zc * m.m1);
  return out;
}

/// Favier et al. (1999): the elements' own volumes and inertias summed, overlaps counted twice
/// (shape/summed_spheres.hpp, with the elements on the z axis).
inline axial_mass summed_axial_spheres(const std::vector<axial_element>& elements) {
  std::vector<element> on_axis;
  on_axis.reserve(elements.size());
  for (const auto& e : elements) on_axis.push_back({{0, 0, e.offset}, e.radius});
  const mass_properties m = summed_spheres(on_axis);
  axial_mass out;
  out.volume = m.volume;
  out.centroid = m.centroid.z();
  out.axial_inertia = m.inertia(2, 2);
  out.transverse_inertia = m.inertia(0, 0);
  return out;
}

}  // namespace pebble::shape::detail
