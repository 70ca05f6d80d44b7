#pragma once
// A general clump: any set of element spheres forming one connected body. Its mass properties
// are those of the union, integrated numerically to a tolerance the caller sets (or supplied,
// for instance from CT or CAD), and its body frame is the principal frame at the centroid.
// docs/physics/clumps.md.
#include <pebble/core/archive.hpp>
#include <pebble/core/error.hpp>
#include <pebble/shape/detail/union_integration.hpp>
#include <pebble/shape/element.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pebble::shape {

class clump {
 public:
  static constexpr std::string_view name = "clump";
  static constexpr bool single_element = false;
  /// Default relative tolerance of the integrated volume and inertia (the last refinement's
  /// change, which over-estimates the error; measured errors are ten times smaller).
  static constexpr double default_tolerance = 1e-5;

  /// Mass properties integrated to `tolerance` (relative, in (0, 0.1]).
  clump(std::string type_name, std::vector<element> elements, double tolerance = default_tolerance)
      : type_name_(std::move(type_name)), input_(std::move(elements)) {
    check_elements();
    pebble::detail::require_in_range(where() + " tolerance", tolerance, 0.0,
                                     pebble::detail::bound::open, 0.1,
                                     pebble::detail::bound::closed);
    if (input_.size() == 1) {  // a sphere: exact
      const double r = input_[0].radius, v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
      set_frame({v, input_[0].centre, 0.4 * v * r * r * mat3::Identity()}, 0);
    } else {
      const auto integral = detail::integrate_union(input_, tolerance);
      set_frame(integral.mass, integral.error_estimate);
    }
  }

  /// Mass properties supplied by the caller (volume, centroid and inertia per unit density in
  /// the elements' frame).
  clump(std::string type_name, std::vector<element> elements, const mass_properties& supplied)
      : type_name_(std::move(type_name)), input_(std::move(elements)) {
    check_elements();
    pebble::detail::require_positive(where() + " supplied volume", supplied.volume);
    pebble::detail::require_finite_vector(where() + " supplied centroid", supplied.centroid);
    check_supplied_inertia(supplied.inertia);
    set_frame(supplied, 0);
  }

  /// An empty description, only to read a checkpoint into (core/archive.hpp).
  explicit clump(pebble::detail::restoring_t) {}
  /// Writes or reads the description as it was built (it is not checked or integrated again).
  template <class Archive>
  void persist(Archive& a) {
    a(type_name_, input_, body_, volume_, error_, centroid_, principal_, frame_);
  }

  const std::string& type_name() const noexcept { return type_name_; }
  /// Elements in the body frame: principal axes, origin at the centroid.
  const std::vector<element>& elements() const noexcept { return body_; }
  /// Elements as given.
  const std::vector<element>& input_elements() const noexcept { return input_; }
  double volume() const noexcept { return volume_; }
  /// Principal moments of inertia per unit density, ascending [m^5]. Moments that differ by no
  /// more than the integration's error estimate (or round-off, 1e-12, for exact and supplied
  /// properties), relative to the trace, are set to their mean: the body is then a symmetric
  /// (or spherical) top to every digit it is known to, and the rotation schemes may use that.
  const vec3& principal_inertia() const noexcept { return principal_; }
  /// Centroid in the input frame [m].
  const vec3& centroid() const noexcept { return centroid_; }
  /// Rotation from the body frame to the input frame: x_input = centroid + frame * x_body.
  const Eigen::Quaterniond& frame() const noexcept { return frame_; }
  /// Relative error estimate of the integrated mass properties (0 when exact or supplied).
  double error_estimate() const noexcept { return error_; }

  void validate(std::string_view) const noexcept {}  // checked on construction
  double mass(double density) const noexcept { return density * volume_; }

  /// Radius of the smallest sphere about the centroid holding every element [m]: what an
  /// insertion, a neighbour search or a container must leave room for.
  double bounding_radius() const noexcept {
    double r = 0;
    for (const auto& e : body_) r = std::max(r, e.centre.norm() + e.radius);
    return r;
  }

  /// The same shape `factor` times larger (EDEM's scale factor): element centres and radii
  /// times `factor`, volume times factor^3, inertia per unit density times factor^5, exactly
  /// (no new integration), in the same body frame. Named `type_name`, or this type's name.
  clump scaled(double factor, std::string type_name = {}) const {
    pebble::detail::require_positive(where() + " scaled: factor", factor);
    clump out = *this;
    if (!type_name.empty()) out.type_name_ = std::move(type_name);
    for (auto* list : {&out.input_, &out.body_})
      for (auto& e : *list) {
        e.centre *= factor;
        e.radius *= factor;
      }
    out.volume_ *= factor * factor * factor;
    out.principal_ *= std::pow(factor, 5);
    out.centroid_ *= factor;
    return out;
  }

  friend bool operator==(const clump& a, const clump& b) {
    return a.type_name_ == b.type_name_ && a.body_ == b.body_ && a.principal_ == b.principal_;
  }

 private:
  std::string where() const { return "clump '" + type_name_ + "'"; }

  void check_elements() const {
    if (input_.empty()) throw invalid_parameter(where() + ": no elements; it needs at least one");
    for (std::size_t k = 0; k < input_.size(); ++k) {
      const std::string at = pebble::detail::concat(where(), " element #", k);
      pebble::detail::require_positive(at + " radius", input_[k].radius);
      pebble::detail::require_finite_vector(at + " centre", input_[k].centre);
    }
    if (const long k = detail::first_disconnected(input_); k >= 0)
      throw invalid_parameter(
          pebble::detail::concat(where(), " element #", k,
                                 " is not connected to element #0 through overlapping or touching "
                                 "elements; a clump must be one body"));
  }

  /// A supplied inertia tensor must be one a real body has: symmetric (to 1e-9 of its largest
  /// entry) with principal moments that satisfy the triangle inequality I3 <= I1 + I2 (to the
  /// same tolerance), the bound every mass distribution meets.
  void check_supplied_inertia(const mat3& inertia) const {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (!std::isfinite(inertia(i, j)))
          throw invalid_parameter(pebble::detail::concat(where(), " supplied inertia (", i, ", ", j,
                                                         ") = ", inertia(i, j), " must be finite"));
    const double scale = inertia.cwiseAbs().maxCoeff();
    const double asymmetry = (inertia - inertia.transpose()).cwiseAbs().maxCoeff();
    if (asymmetry > 1e-9 * scale)
      throw invalid_parameter(pebble::detail::concat(
          where(), " supplied inertia is not symmetric: |I - I^T| = ", asymmetry,
          "; allowed range [0, ", 1e-9 * scale, "] (1e-9 of its largest entry)"));
    const vec3 moments = Eigen::SelfAdjointEigenSolver<mat3>(inertia).eigenvalues();
    if (moments.z() > (moments.x() + moments.y()) * (1 + 1e-9))
      throw invalid_parameter(
          pebble::detail::concat(where(), " supplied inertia has principal moments ", moments.x(),
                                 ", ", moments.y(), ", ", moments.z(),
                                 ": the largest exceeds the sum of the others, which no body does "
                                 "(allowed range of I3: (0, I1 + I2])"));
  }

  void set_frame(const mass_properties& m, double error) {
    Eigen::SelfAdjointEigenSolver<mat3> solver(m.inertia);
    const vec3 moments = solver.eigenvalues();
    if (solver.info() != Eigen::Success || !(moments.minCoeff() > 0) ||
        !std::isfinite(moments.maxCoeff()))
      throw invalid_parameter(pebble::detail::concat(
          where(), ": the inertia tensor is degenerate (principal moments ", moments.x(), ", ",
          moments.y(), ", ", moments.z(), "); allowed range (0, inf) for each"));
    mat3 axes = solver.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);  // right-handed body frame
    volume_ = m.volume;
    centroid_ = m.centroid;
    principal_ = equalise_close_moments(moments, std::max(error, 1e-12) * moments.sum());
    frame_ = Eigen::Quaterniond(axes).normalized();
    error_ = error;
    body_.clear();
    for (const auto& e : input_)
      body_.push_back({axes.transpose() * (e.centre - centroid_), e.radius});
  }

  /// Ascending moments with the pairs closer than `tolerance` set to their mean (all three when
  /// both gaps are).
  static vec3 equalise_close_moments(vec3 moments, double tolerance) {
    const bool low = moments.y() - moments.x() <= tolerance;
    const bool high = moments.z() - moments.y() <= tolerance;
    if (low && high) return vec3::Constant(moments.mean());
    if (low) moments.x() = moments.y() = 0.5 * (moments.x() + moments.y());
    if (high) moments.y() = moments.z() = 0.5 * (moments.y() + moments.z());
    return moments;
  }

  std::string type_name_;
  std::vector<element> input_, body_;
  double volume_ = 0, error_ = 0;
  vec3 centroid_ = vec3::Zero(), principal_ = vec3::Zero();
  Eigen::Quaterniond frame_ = Eigen::Quaterniond::Identity();
};

}  // namespace pebble::shape
