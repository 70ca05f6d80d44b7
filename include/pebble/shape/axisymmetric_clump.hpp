#pragma once
// Favier et al. (1999) multi-element particle: element spheres of any radii with centres on one
// body axis, overlapping or touching. The body is described by its axis alone, and its inertia
// is I = I_t (1 - a a^T) + I_a a a^T, so the inverse is analytic and no quaternion is needed.
// docs/physics/clumps.md.
#include <pebble/core/archive.hpp>
#include <pebble/core/error.hpp>
#include <pebble/shape/detail/axial_union.hpp>
#include <pebble/shape/element.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pebble::shape {

class axisymmetric_clump {
 public:
  /// How the mass properties are computed.
  enum class mass_model {
    exact_union,    ///< the union of the elements, integrated exactly (the default)
    sum_of_spheres  ///< Favier et al. (1999): element volumes and inertias summed, overlaps twice
  };

  static constexpr std::string_view name = "axisymmetric_clump";
  static constexpr bool single_element = false;

  /// `elements` give offsets along the axis from any origin; they are stored relative to the
  /// centroid. Throws invalid_parameter naming the type and the element for an empty list, a
  /// radius outside (0, inf), a non-finite offset, or elements that do not form one body.
  axisymmetric_clump(std::string type_name, std::vector<axial_element> elements,
                     mass_model model = mass_model::exact_union)
      : type_name_(std::move(type_name)), elements_(std::move(elements)), model_(model) {
    const std::string where = "axisymmetric_clump '" + type_name_ + "'";
    if (elements_.empty()) throw invalid_parameter(where + ": no elements; it needs at least one");
    for (std::size_t k = 0; k < elements_.size(); ++k) {
      const std::string at = pebble::detail::concat(where, " element #", k);
      pebble::detail::require_positive(at + " radius", elements_[k].radius);
      pebble::detail::require_finite(at + " offset", elements_[k].offset);
    }
    double gap = 0;
    const auto exact = detail::exact_axial_union(elements_, &gap);
    if (!exact)
      throw invalid_parameter(
          pebble::detail::concat(where, ": the elements leave a gap at offset ", gap,
                                 " m; they must overlap or touch to form one body"));
    mass_ = model == mass_model::exact_union ? *exact : detail::summed_axial_spheres(elements_);
    // Radii so small (or so large) that the volume or the moments underflow or overflow leave
    // no body to move.
    pebble::detail::require_positive(where + ": volume", mass_.volume);
    pebble::detail::require_positive(where + ": axial inertia per density", mass_.axial_inertia);
    pebble::detail::require_positive(where + ": transverse inertia per density",
                                     mass_.transverse_inertia);
    for (auto& e : elements_) e.offset -= mass_.centroid;
  }

  /// An empty description, only to read a checkpoint into (core/archive.hpp).
  explicit axisymmetric_clump(pebble::detail::restoring_t) {}
  /// Writes or reads the description as it was built (it is not checked again).
  template <class Archive>
  void persist(Archive& a) {
    a(type_name_, elements_, model_, mass_);
  }

  const std::string& type_name() const noexcept { return type_name_; }
  /// Elements, offsets measured from the centroid.
  const std::vector<axial_element>& elements() const noexcept { return elements_; }
  mass_model model() const noexcept { return model_; }
  /// Offset of the centroid in the offsets the clump was given with [m].
  double centroid_offset() const noexcept { return mass_.centroid; }
  double volume() const noexcept { return mass_.volume; }
  /// Moments of inertia per unit density [m^5]: about the axis, and about a transverse axis
  /// through the centroid.
  double axial_inertia() const noexcept { return mass_.axial_inertia; }
  double transverse_inertia() const noexcept { return mass_.transverse_inertia; }

  void validate(std::string_view) const noexcept {}  // checked on construction
  double mass(double density) const noexcept { return density * mass_.volume; }

  /// Radius of the smallest sphere about the centroid holding every element [m].
  double bounding_radius() const noexcept {
    double r = 0;
    for (const auto& e : elements_) r = std::max(r, std::abs(e.offset) + e.radius);
    return r;
  }

  /// The same shape `factor` times larger: offsets and radii times `factor`, volume times
  /// factor^3 and inertias per unit density times factor^5, exactly (either mass model).
  /// Named `type_name`, or this type's name.
  axisymmetric_clump scaled(double factor, std::string type_name = {}) const {
    const std::string where = "axisymmetric_clump '" + type_name_ + "' scaled: factor";
    pebble::detail::require_positive(where, factor);
    axisymmetric_clump out = *this;
    if (!type_name.empty()) out.type_name_ = std::move(type_name);
    for (auto& e : out.elements_) {
      e.offset *= factor;
      e.radius *= factor;
    }
    const double f5 = std::pow(factor, 5);
    out.mass_.volume *= factor * factor * factor;
    out.mass_.centroid *= factor;
    out.mass_.axial_inertia *= f5;
    out.mass_.transverse_inertia *= f5;
    return out;
  }

  friend bool operator==(const axisymmetric_clump& a, const axisymmetric_clump& b) {
    return a.model_ == b.model_ && a.type_name_ == b.type_name_ && a.elements_ == b.elements_;
  }

 private:
  std::string type_name_;
  std::vector<axial_element> elements_;
  mass_model model_;
  detail::axial_mass mass_;
};

}  // namespace pebble::shape
