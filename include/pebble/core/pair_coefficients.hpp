#pragma once
// Per material pair, everything the force laws need that does not change during a run, computed
// once so that the force loop does no logarithms and no divisions by material constants.
#include <pebble/core/materials.hpp>

#include <cmath>
#include <numbers>
#include <vector>

namespace pebble {

struct pair_coefficients {
  double effective_young = 0;   ///< E*, 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j   [Pa]
  double effective_shear = 0;   ///< G*, 1/G* = 2(2 - nu_i)(1 + nu_i)/E_i + (same for j) [Pa]
  double shear_young_root = 0;  ///< sqrt(G*/E*): the Mindlin damping from the Hertz one
  double damping_ratio = 0;     ///< beta = ln e / sqrt(ln^2 e + pi^2), in (-1, 0]
  double friction = 0;          ///< mu_s
  double rolling_friction = 0;  ///< mu_r (unit set by the rolling model)
  double restitution = 1;       ///< e, kept for reports
};

/// Compliance terms of one material; zero for a rigid one.
inline double normal_compliance(const resolved_material& m) noexcept {
  return m.rigid() ? 0.0 : (1 - m.poisson_ratio * m.poisson_ratio) / m.young_modulus;
}
inline double shear_compliance(const resolved_material& m) noexcept {
  return m.rigid() ? 0.0 : 2 * (2 - m.poisson_ratio) * (1 + m.poisson_ratio) / m.young_modulus;
}

/// beta of PHYSICS.md: negative for e < 1, zero for e = 1.
inline double damping_ratio_from_restitution(double e) noexcept {
  const double log_e = std::log(e);
  return log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
}

inline pair_coefficients make_pair_coefficients(const resolved_material& a,
                                                const resolved_material& b,
                                                const pair_parameters& p) noexcept {
  pair_coefficients c;
  c.effective_young = 1 / (normal_compliance(a) + normal_compliance(b));
  c.effective_shear = 1 / (shear_compliance(a) + shear_compliance(b));
  c.shear_young_root = std::sqrt(c.effective_shear / c.effective_young);
  c.damping_ratio = damping_ratio_from_restitution(p.restitution);
  c.friction = p.friction;
  c.rolling_friction = p.rolling_friction;
  c.restitution = p.restitution;
  return c;
}

namespace detail {

/// Square table over material ids; pairs the user did not define are flagged as missing.
class pair_table {
 public:
  explicit pair_table(const materials& mats)
      : n_(mats.size()), entries_(n_ * n_), defined_(n_ * n_) {
    for (std::uint32_t a = 0; a < n_; ++a)
      for (std::uint32_t b = 0; b < n_; ++b) {
        const material_id ia{a}, ib{b};
        if (!mats.has_pair(ia, ib)) continue;
        entries_[a * n_ + b] = make_pair_coefficients(mats[ia], mats[ib], mats.pair(ia, ib));
        defined_[a * n_ + b] = true;
      }
  }
  const pair_coefficients& operator()(std::uint32_t a, std::uint32_t b) const noexcept {
    return entries_[a * n_ + b];
  }
  /// The coefficients of material a with every material, indexed by the other's id.
  const pair_coefficients* row(std::uint32_t a) const noexcept { return entries_.data() + a * n_; }
  bool defined(std::uint32_t a, std::uint32_t b) const noexcept { return defined_[a * n_ + b]; }
  std::size_t materials() const noexcept { return n_; }

 private:
  std::size_t n_;
  std::vector<pair_coefficients> entries_;
  std::vector<bool> defined_;
};

}  // namespace detail
}  // namespace pebble
