#pragma once
// Materials (bulk properties of one substance) and pair parameters (what two materials do when
// they touch). A simulation copies the registry when it is constructed.
#include <pebble/core/error.hpp>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pebble {

/// Bulk elastic properties, SI units. Give exactly one of young_modulus and shear_modulus; the
/// other follows from E = 2 G (1 + nu). For a wall that does not deform, use
/// materials::add_rigid() (or an infinite modulus): only walls may be rigid.
struct material {
  double density = 0;                                  ///< kg/m^3, in (0, inf)
  std::optional<double> young_modulus = std::nullopt;  ///< Pa, in (0, inf]
  std::optional<double> shear_modulus = std::nullopt;  ///< Pa, in (0, inf]
  double poisson_ratio = 0;                            ///< dimensionless, in (-1, 0.5)
};

/// What happens when two materials touch.
struct pair_parameters {
  /// Normal coefficient of restitution, in [0, 1]: the ratio of rebound to approach speed of a
  /// normal impact, as achieved (contact laws' damping_rule); 0 is a fully plastic impact.
  double restitution = 0;
  double friction = 0;          ///< sliding (Coulomb) friction coefficient mu_s, in [0, inf)
  double rolling_friction = 0;  ///< mu_r, in [0, inf); its unit is the rolling model's (docs)
  /// The rolling friction as a length eta [m], in [0, inf), in place of mu_r R (Zhou et al.
  /// 2002, EDEM and the Santos paper give it in mm): the torque's lever is then eta whatever
  /// the radius. At most one of rolling_friction and rolling_friction_length is non-zero.
  double rolling_friction_length = 0;
};

struct material_id {
  std::uint32_t index = 0;
  friend bool operator==(material_id, material_id) = default;
};

/// A material with both moduli resolved.
struct resolved_material {
  double density;
  double young_modulus;
  double shear_modulus;
  double poisson_ratio;
  bool rigid() const noexcept { return std::isinf(young_modulus); }
};

class materials {
 public:
  /// Validates and stores a material; the id indexes it in this registry.
  material_id add(const material& m) {
    const std::string at = detail::concat("material #", entries_.size());
    detail::require_positive(at + ".density", m.density);
    detail::require_in_range(at + ".poisson_ratio", m.poisson_ratio, -1.0, detail::bound::open, 0.5,
                             detail::bound::open);
    if (m.young_modulus.has_value() == m.shear_modulus.has_value())
      throw invalid_parameter(at + ": give exactly one of young_modulus and shear_modulus");
    const auto modulus_ok = [&](const char* name, double value) {
      detail::require_in_range(at + "." + name, value, 0.0, detail::bound::open, detail::infinity,
                               detail::bound::closed);
    };
    resolved_material r{m.density, 0, 0, m.poisson_ratio};
    if (m.young_modulus) {
      modulus_ok("young_modulus", *m.young_modulus);
      r.young_modulus = *m.young_modulus;
      r.shear_modulus = r.young_modulus / (2 * (1 + r.poisson_ratio));
    } else {
      modulus_ok("shear_modulus", *m.shear_modulus);
      r.shear_modulus = *m.shear_modulus;
      r.young_modulus = 2 * r.shear_modulus * (1 + r.poisson_ratio);
    }
    entries_.push_back(r);
    grow_pairs();
    return material_id{static_cast<std::uint32_t>(entries_.size() - 1)};
  }

  /// A rigid material (infinite modulus), for walls that do not deform: E* and G* of its pairs
  /// are the particle material's alone. Walls have no mass, so it needs no density and no
  /// Poisson ratio; particles may not use it.
  material_id add_rigid() {
    entries_.push_back({0, detail::infinity, detail::infinity, 0});
    grow_pairs();
    return material_id{static_cast<std::uint32_t>(entries_.size() - 1)};
  }

  /// Sets the parameters of the (symmetric) pair a-b.
  void pair(material_id a, material_id b, const pair_parameters& p) {
    check_id("pair: first material", a);
    check_id("pair: second material", b);
    const std::string at =
        detail::concat("pair (material #", a.index, ", material #", b.index, ")");
    detail::require_in_range(at + ".restitution", p.restitution, 0.0, detail::bound::closed, 1.0,
                             detail::bound::closed);
    detail::require_non_negative(at + ".friction", p.friction);
    detail::require_non_negative(at + ".rolling_friction", p.rolling_friction);
    detail::require_non_negative(at + ".rolling_friction_length", p.rolling_friction_length);
    if (p.rolling_friction > 0 && p.rolling_friction_length > 0)
      throw invalid_parameter(
          detail::concat(at, ": rolling_friction = ", p.rolling_friction,
                         " and rolling_friction_length = ", p.rolling_friction_length,
                         " m are both set; give the rolling friction either as a "
                         "coefficient or as a length (the other 0)"));
    pairs_[a.index * size() + b.index] = p;
    pairs_[b.index * size() + a.index] = p;
  }

  /// Writes or reads the materials and pair parameters (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(entries_, pairs_);
    a.require(pairs_.size() == entries_.size() * entries_.size(),
              "the pair parameters do not match the materials");
  }

  std::size_t size() const noexcept { return entries_.size(); }

  const resolved_material& operator[](material_id id) const {
    check_id("material", id);
    return entries_[id.index];
  }

  bool has_pair(material_id a, material_id b) const {
    return a.index < size() && b.index < size() && pairs_[a.index * size() + b.index].has_value();
  }

  const pair_parameters& pair(material_id a, material_id b) const {
    if (!has_pair(a, b))
      throw invalid_parameter(detail::concat("no pair parameters for material #", a.index,
                                             " with material #", b.index,
                                             "; call materials::pair(a, b, {...}) first"));
    return *pairs_[a.index * size() + b.index];
  }

 private:
  /// Re-indexes the square pair table after a material was added.
  void grow_pairs() {
    const std::size_t n = entries_.size(), old_n = n - 1;
    std::vector<std::optional<pair_parameters>> grown(n * n);
    for (std::size_t a = 0; a < old_n; ++a)
      for (std::size_t b = 0; b < old_n; ++b) grown[a * n + b] = pairs_[a * old_n + b];
    pairs_ = std::move(grown);
  }

  void check_id(const char* what, material_id id) const {
    if (id.index >= size())
      throw invalid_parameter(detail::concat(what, " id = ", id.index,
                                             " is outside the allowed range [0, ", size(), ")"));
  }

  std::vector<resolved_material> entries_;
  std::vector<std::optional<pair_parameters>> pairs_;
};

}  // namespace pebble
