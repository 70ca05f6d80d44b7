#pragma once
// What a scene must satisfy when a particle or a wall enters it: finite state, a material that
// may be used, pair parameters towards every material it can meet, nothing behind a wall. The
// checks own one piece of data, which materials particles and walls already use; everything
// else they are given.
#include <pebble/core/error.hpp>
#include <pebble/core/materials.hpp>
#include <pebble/core/vec3.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace pebble::detail {

class scene_checks {
 public:
  explicit scene_checks(std::size_t materials)
      : particle_materials_(materials, false), wall_materials_(materials, false) {}

  /// Checks what every new body must satisfy; returns its material.
  template <class Shape, class Pairs>
  const resolved_material& new_body(const std::string& where, const Shape& shape, material_id mat,
                                    const vec3& position, const vec3& velocity,
                                    const vec3& angular_velocity, const materials& mats,
                                    const Pairs& pairs) const {
    shape.validate(where);
    require_finite_vector(where + " position", position);
    require_finite_vector(where + " velocity", velocity);
    require_finite_vector(where + " angular_velocity", angular_velocity);
    const resolved_material& m = mats[mat];
    if (m.rigid())
      throw invalid_parameter(concat(where, ": material #", mat.index,
                                     " is rigid (infinite modulus); only walls may be rigid"));
    require_pairs(where, mat, false, mats, pairs);
    return m;
  }

  /// Checks a new wall's material (which may be rigid) against the materials in use.
  template <class Pairs>
  void new_wall(const std::string& where, material_id mat, const materials& mats,
                const Pairs& pairs) const {
    (void)mats[mat];
    require_pairs(where, mat, true, mats, pairs);
  }

  /// Records that particles, or walls, now use `mat`.
  void particle_uses(material_id mat) { particle_materials_[mat.index] = true; }
  void wall_uses(material_id mat) { wall_materials_[mat.index] = true; }

  /// Throws unless every element sphere (centre, radius) overlaps every wall by at most
  /// `limit` times its radius (the run's overlap limit, which the first step would enforce).
  template <class Walls>
  static void clear_of_walls(const std::string& where,
                             const std::vector<std::pair<vec3, double>>& elements,
                             const Walls& walls, double limit) {
    walls.for_each_set([&](const auto& set) {
      for (std::size_t w = 0; w < set.walls.size(); ++w)
        if (set.enabled[w])
          for (const auto& [x, r] : elements)
            within_overlap_limit(where, x, r, set.walls[w], w, limit);
    });
  }

  /// Throws if an element of `radius` centred at x overlaps wall w (number wall_index) by more
  /// than `limit` times its radius; the distance is unsigned for walls touched from both sides.
  template <class Wall>
  static void within_overlap_limit(const std::string& where, const vec3& x, double radius,
                                   const Wall& w, std::size_t wall_index, double limit) {
    const double d = w.signed_distance(x);
    const double overlap = radius - (Wall::two_sided ? std::abs(d) : d);
    if (overlap > limit * radius)
      throw invalid_parameter(concat(
          where, " at (", x.x(), ", ", x.y(), ", ", x.z(), ") overlaps ", Wall::name, " wall #",
          wall_index, " by ", overlap, " m, more than the overlap limit ", limit,
          " times its radius ", radius, "; allowed overlap range [0, ", limit * radius, "]"));
  }

  /// Writes or reads which materials particles and walls use (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(particle_materials_, wall_materials_);
  }

 private:
  /// A particle material needs pairs with itself, the other particles' and the walls'
  /// materials; a wall material only with the particles' (walls never touch each other).
  template <class Pairs>
  void require_pairs(const std::string& where, material_id mat, bool for_wall,
                     const materials& mats, const Pairs& pairs) const {
    for (std::uint32_t other = 0; other < mats.size(); ++other) {
      const bool meets = particle_materials_[other] ||
                         (!for_wall && (wall_materials_[other] || other == mat.index));
      if (meets && !pairs.defined(mat.index, other))
        throw invalid_parameter(
            concat(where, ": no pair parameters for material #", mat.index, " with material #",
                   other, "; call materials::pair before constructing the simulation"));
    }
  }

  std::vector<bool> particle_materials_, wall_materials_;
};

}  // namespace pebble::detail
