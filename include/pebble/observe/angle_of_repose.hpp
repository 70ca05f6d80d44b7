#pragma once
// Angle of repose of a heap from its free surface: the particles whose centres lie in a band
// (a slab at the front wall, a slice through a cone's axis) are binned along a horizontal
// direction, the surface height of each bin taken as the top of its highest particle, and a
// straight line fitted to the heights by least squares between two positions that leave out
// the crest and the toe (each bin's point is its highest particle's top and position). The angle is
// atan |slope| and its uncertainty the standard error of the slope carried through atan (sigma_b /
// (1 + b^2)); the Santos flow box averages four such angles, two piles seen from the front and the
// back (its Eq. 6), which surface_angle gives one at a time. Bins without a particle are left out
// of the fit.
#include <pebble/core/error.hpp>
#include <pebble/core/particle_id.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/wall/direction.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

namespace pebble {

/// Where and how to read a heap's surface.
template <class Band>
struct surface_profile {
  Band band;  ///< particles whose centres it holds (a region of insert/regions.hpp)
  vec3 along = vec3::UnitX();  ///< horizontal direction the slope is measured along
  vec3 up = vec3::UnitZ();
  double from = 0, to = 0;  ///< the fitted range of positions along `along` [m]
  double bin = 0;           ///< bin width [m], about a particle diameter
};

struct repose_angle {
  double degrees = 0;      ///< atan |slope|
  double uncertainty = 0;  ///< one standard error [degrees]
  double slope = 0;        ///< dh/ds of the fitted line
  double intercept = 0;    ///< h at s = 0 [m]
  std::size_t bins = 0;    ///< bins with particles used in the fit
};

/// The angle of the free surface described by `profile`; see the header comment. Throws
/// invalid_parameter for a bad profile or when fewer than three bins hold particles.
template <class Simulation, class Band>
repose_angle surface_angle(const Simulation& sim, surface_profile<Band> profile) {
  const char* where = "surface_angle";
  profile.band.prepare(detail::concat(where, ": band"));
  profile.up = wall::detail::unit_direction(detail::concat(where, ": up"), profile.up);
  profile.along = wall::detail::unit_direction(detail::concat(where, ": along"), profile.along);
  if (std::abs(profile.along.dot(profile.up)) > 1e-9)
    throw invalid_parameter(detail::concat(where, ": along . up = ", profile.along.dot(profile.up),
                                           "; along must be horizontal (allowed range [0, 0])"));
  detail::require_positive(detail::concat(where, ": bin"), profile.bin);
  detail::require_in_range(detail::concat(where, ": to"), profile.to, profile.from,
                           detail::bound::open, detail::infinity, detail::bound::open);
  const auto bins = static_cast<std::size_t>(std::ceil((profile.to - profile.from) / profile.bin));
  std::vector<double> top(bins, -detail::infinity), at(bins, 0);
  const auto& b = sim.bodies();
  const auto& x = b.element_positions();
  const auto& r = b.element_radii();
  for (const particle_id p : sim.particles()) {
    if (!profile.band.holds(sim.position(p), 0)) continue;
    const std::uint32_t slot = sim.slot_of(p);
    for (std::uint32_t e = b.first_element(slot); e < b.first_element(slot + 1); ++e) {
      const double s = x[e].dot(profile.along) - profile.from;
      if (s < 0 || s >= profile.to - profile.from) continue;
      const auto k = std::min(bins - 1, static_cast<std::size_t>(s / profile.bin));
      const double height = x[e].dot(profile.up) + r[e];
      if (height > top[k]) {
        top[k] = height;
        at[k] = s + profile.from;
      }
    }
  }
  // Least squares h = a + b s over the bins' highest points.
  double n = 0, ss = 0, sh = 0, sss = 0, ssh = 0;
  for (std::size_t k = 0; k < bins; ++k) {
    if (!std::isfinite(top[k])) continue;
    const double s = at[k];
    n += 1;
    ss += s;
    sh += top[k];
    sss += s * s;
    ssh += s * top[k];
  }
  if (n < 3)
    throw invalid_parameter(detail::concat(where, ": ", n,
                                           " bins hold particles; at least 3 are needed to fit "
                                           "and judge a slope"));
  const double var = sss - ss * ss / n;
  repose_angle out;
  out.slope = (ssh - ss * sh / n) / var;
  out.intercept = (sh - out.slope * ss) / n;
  double residual = 0;
  for (std::size_t k = 0; k < bins; ++k) {
    if (!std::isfinite(top[k])) continue;
    const double s = at[k];
    const double d = top[k] - (out.intercept + out.slope * s);
    residual += d * d;
  }
  const double slope_error = std::sqrt(residual / (n - 2) / var);
  constexpr double degrees = 180 / std::numbers::pi;
  out.degrees = std::atan(std::abs(out.slope)) * degrees;
  out.uncertainty = slope_error / (1 + out.slope * out.slope) * degrees;
  out.bins = static_cast<std::size_t>(n);
  return out;
}

}  // namespace pebble
