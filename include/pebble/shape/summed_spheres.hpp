#pragma once
// Favier et al. (1999), eqs. 9-11: a clump's mass properties as the sum of its elements' own,
// each element a full sphere, so that the volume where elements overlap is counted once per
// element. This is what multi-sphere codes did before the union was integrated; pebble's
// default is the exact union (shape/clump.hpp). It is given to a general clump as supplied mass
// properties, `clump(name, elements, summed_spheres(elements))`; an axisymmetric clump has it as
// mass_model::sum_of_spheres. docs/physics/clumps.md.
#include <pebble/shape/element.hpp>

#include <numbers>
#include <vector>

namespace pebble::shape {

/// Volume, centroid and inertia about the centroid per unit density, in the elements' frame, of
/// the elements taken as separate spheres: V = sum V_s, x_c = sum V_s x_s / V,
/// I = sum [2/5 V_s r_s^2 1 + V_s (|d_s|^2 1 - d_s d_s^T)] with d_s = x_s - x_c.
inline mass_properties summed_spheres(const std::vector<element>& elements) {
  mass_properties m;
  vec3 first_moment = vec3::Zero();
  for (const element& e : elements) {
    const double v = 4.0 / 3.0 * std::numbers::pi * e.radius * e.radius * e.radius;
    m.volume += v;
    first_moment += v * e.centre;
  }
  m.centroid = first_moment / m.volume;
  for (const element& e : elements) {
    const double v = 4.0 / 3.0 * std::numbers::pi * e.radius * e.radius * e.radius;
    const vec3 d = e.centre - m.centroid;
    m.inertia += (0.4 * v * e.radius * e.radius + v * d.squaredNorm()) * mat3::Identity() -
                 v * d * d.transpose();
  }
  return m;
}

}  // namespace pebble::shape
