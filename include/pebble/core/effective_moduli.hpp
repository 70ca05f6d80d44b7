#pragma once
// Effective elastic moduli of two touching materials (Johnson, Contact Mechanics, 1985, ch. 4
// and 7): the Hertz modulus E* and the Mindlin shear modulus G*. A rigid material adds no
// compliance. docs/physics/contact.md.
#include <pebble/core/materials.hpp>

namespace pebble {

/// (1 - nu^2) / E of one material; zero for a rigid one [1/Pa].
inline double normal_compliance(const resolved_material& m) noexcept {
  return m.rigid() ? 0.0 : (1 - m.poisson_ratio * m.poisson_ratio) / m.young_modulus;
}
/// 2 (2 - nu)(1 + nu) / E of one material; zero for a rigid one [1/Pa].
inline double shear_compliance(const resolved_material& m) noexcept {
  return m.rigid() ? 0.0 : 2 * (2 - m.poisson_ratio) * (1 + m.poisson_ratio) / m.young_modulus;
}

/// E*, 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b [Pa].
inline double effective_young(const resolved_material& a, const resolved_material& b) noexcept {
  return 1 / (normal_compliance(a) + normal_compliance(b));
}
/// G*, 1/G* = 2(2 - nu_a)(1 + nu_a)/E_a + 2(2 - nu_b)(1 + nu_b)/E_b [Pa].
inline double effective_shear(const resolved_material& a, const resolved_material& b) noexcept {
  return 1 / (shear_compliance(a) + shear_compliance(b));
}

}  // namespace pebble
