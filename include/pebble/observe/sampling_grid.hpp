#pragma once
// Sampling grids (LIGGGHTS's ave/euler, MercuryDPM's coarse-graining on cells, EDEM's grid bins):
// space cut into cells, cartesian or cylindrical about an axis, and per cell over a time window
// the number of particles, the mean and the spread of their velocity components (x, y, z; or
// radial, tangential, axial about the axis), a histogram of one component, the solid fraction
// and the mean coordination number. A particle belongs to the cell holding its centre and
// brings its whole volume (centre counting: unbiased for cells larger than a particle, noisy
// for smaller ones). An observer: each call adds one sample of the current state to the window;
// reset() starts a new window. io/cell_writer.hpp writes a window to CSV.
#include <pebble/core/error.hpp>
#include <pebble/core/particle_id.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/observe/once_per_step.hpp>
#include <pebble/observe/packing.hpp>
#include <pebble/wall/direction.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pebble {

/// Cells of the box [low, high] cut into counts[0] x counts[1] x counts[2]; components x, y, z.
struct cartesian_cells {
  vec3 low = vec3::Zero(), high = vec3::Zero();
  std::array<std::size_t, 3> counts{1, 1, 1};

  static constexpr std::array<const char*, 3> component_names{"vx", "vy", "vz"};
  static constexpr std::array<const char*, 3> coordinate_names{"x", "y", "z"};

  void prepare(const std::string& where) const {
    for (int k = 0; k < 3; ++k) {
      if (!(high[k] > low[k]) || !std::isfinite(high[k] - low[k]))
        throw invalid_parameter(detail::concat(where, ": high[", k, "] = ", high[k],
                                               "; allowed range (low[", k, "] = ", low[k],
                                               ", inf): the grid has no volume"));
      if (counts[static_cast<std::size_t>(k)] == 0)
        throw invalid_parameter(
            detail::concat(where, ": counts[", k, "] = 0; allowed range [1, inf)"));
    }
  }
  std::size_t size() const noexcept { return counts[0] * counts[1] * counts[2]; }
  /// The cell holding x, or none.
  std::optional<std::size_t> cell_of(const vec3& x) const noexcept {
    std::array<std::size_t, 3> c{};
    for (int k = 0; k < 3; ++k) {
      const double u = (x[k] - low[k]) / (high[k] - low[k]);
      if (!(u >= 0 && u < 1)) return std::nullopt;
      c[static_cast<std::size_t>(k)] =
          static_cast<std::size_t>(u * static_cast<double>(counts[static_cast<std::size_t>(k)]));
    }
    return (c[2] * counts[1] + c[1]) * counts[0] + c[0];
  }
  double volume(std::size_t) const noexcept {
    return (high - low).prod() / static_cast<double>(size());
  }
  /// The cell's centre in the grid's coordinates.
  vec3 centre(std::size_t cell) const noexcept {
    const std::size_t i = cell % counts[0], j = cell / counts[0] % counts[1],
                      k = cell / (counts[0] * counts[1]);
    const vec3 step =
        (high - low)
            .cwiseQuotient(vec3(static_cast<double>(counts[0]), static_cast<double>(counts[1]),
                                static_cast<double>(counts[2])));
    return low + step.cwiseProduct(
                     vec3(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k)) +
                     vec3::Constant(0.5));
  }
  /// The velocity's components in the grid's frame.
  vec3 components(const vec3&, const vec3& v) const noexcept { return v; }
};

/// The names of a cylindrical layout's velocity components and of its coordinates.
inline constexpr std::array<const char*, 3> cylindrical_component_names{"v_radial", "v_tangential",
                                                                        "v_axial"};
inline constexpr std::array<const char*, 3> cylindrical_coordinate_names{"r", "theta", "z"};

/// The velocity v of a particle at x in components radial, tangential (counterclockwise about the
/// unit `axis`) and axial about the axis through `base`, at the particle's own position.
inline vec3 cylindrical_components(const vec3& base, const vec3& axis, const vec3& x,
                                   const vec3& v) noexcept {
  const vec3 offset = x - base;
  const vec3 radial = offset - offset.dot(axis) * axis;
  const double rho = radial.norm();
  if (!(rho > 0)) return {0, 0, v.dot(axis)};  // on the axis: no radial direction
  const vec3 e_r = radial / rho, e_t = axis.cross(e_r);
  return {v.dot(e_r), v.dot(e_t), v.dot(axis)};
}

/// Cells of the cylinder of `radius` about the segment from `base` along `axis` for `length`,
/// cut into counts[0] rings of equal width, counts[1] sectors (angle measured from a fixed
/// direction perpendicular to the axis, counterclockwise about it) and counts[2] layers;
/// components radial, tangential (counterclockwise about the axis) and axial.
struct cylindrical_cells {
  vec3 base = vec3::Zero();
  vec3 axis = vec3::UnitZ();  ///< normalised by prepare
  double radius = 0, length = 0;
  std::array<std::size_t, 3> counts{1, 1, 1};
  /// Angles are measured from `reference` towards `across` (set by prepare: any direction
  /// perpendicular to the axis, and axis x reference).
  vec3 reference = vec3::UnitX(), across = vec3::UnitY();

  static constexpr auto component_names = cylindrical_component_names;
  static constexpr auto coordinate_names = cylindrical_coordinate_names;

  void prepare(const std::string& where) {
    detail::require_finite_vector(detail::concat(where, ": base"), base);
    axis = wall::detail::unit_direction(detail::concat(where, ": axis"), axis);
    detail::require_positive(detail::concat(where, ": radius"), radius);
    detail::require_positive(detail::concat(where, ": length"), length);
    for (int k = 0; k < 3; ++k)
      if (counts[static_cast<std::size_t>(k)] == 0)
        throw invalid_parameter(
            detail::concat(where, ": counts[", k, "] = 0; allowed range [1, inf)"));
    reference = wall::detail::any_perpendicular(axis);
    across = axis.cross(reference);
  }
  std::size_t size() const noexcept { return counts[0] * counts[1] * counts[2]; }
  std::optional<std::size_t> cell_of(const vec3& x) const noexcept {
    const vec3 c = cylindrical(x);
    if (!(c[0] < radius) || !(c[2] >= 0 && c[2] < length)) return std::nullopt;
    const auto part = [](double u, std::size_t n) {
      return std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)));
    };
    const std::size_t i = part(c[0] / radius, counts[0]),
                      j = part(c[1] / (2 * std::numbers::pi), counts[1]),
                      k = part(c[2] / length, counts[2]);
    return (k * counts[1] + j) * counts[0] + i;
  }
  double volume(std::size_t cell) const noexcept {
    const double ring = radius / static_cast<double>(counts[0]);
    const double inner = static_cast<double>(cell % counts[0]) * ring, outer = inner + ring;
    return std::numbers::pi * (outer * outer - inner * inner) / static_cast<double>(counts[1]) *
           length / static_cast<double>(counts[2]);
  }
  /// The cell's centre as (r, theta, z).
  vec3 centre(std::size_t cell) const noexcept {
    const std::size_t i = cell % counts[0], j = cell / counts[0] % counts[1],
                      k = cell / (counts[0] * counts[1]);
    return {(static_cast<double>(i) + 0.5) * radius / static_cast<double>(counts[0]),
            (static_cast<double>(j) + 0.5) * 2 * std::numbers::pi / static_cast<double>(counts[1]),
            (static_cast<double>(k) + 0.5) * length / static_cast<double>(counts[2])};
  }
  vec3 components(const vec3& x, const vec3& v) const noexcept {
    return cylindrical_components(base, axis, x, v);
  }

 private:
  /// (r, theta in [0, 2 pi), z) of x.
  vec3 cylindrical(const vec3& x) const noexcept {
    const vec3 offset = x - base;
    const double z = offset.dot(axis);
    double theta = std::atan2(offset.dot(across), offset.dot(reference));
    if (theta < 0) theta += 2 * std::numbers::pi;
    return {(offset - z * axis).norm(), theta, z};
  }
};

/// A histogram of one velocity component (0, 1 or 2 of the layout's components): `bins` bins
/// over [low, high]; values outside fall in the first or last bin.
struct component_histogram {
  int component = 0;
  double low = 0, high = 0;
  std::size_t bins = 0;
};

/// One cell's statistics over the window.
struct cell_statistics {
  double particles = 0;               ///< mean number of particles per sample
  vec3 mean_velocity = vec3::Zero();  ///< per component, over all particle-samples [m/s]
  vec3 velocity_deviation = vec3::Zero();
  double solid_fraction = 0;      ///< mean over the samples
  double coordination = 0;        ///< mean contacts per particle (walls included)
  std::vector<double> histogram;  ///< fractions of the particle-samples per bin
};

template <class Layout>
class sampling_grid {
 public:
  explicit sampling_grid(Layout layout, std::optional<component_histogram> histogram = {})
      : layout_(std::move(layout)), histogram_(histogram) {
    layout_.prepare("sampling_grid: layout");
    if (histogram_) {
      const auto& h = *histogram_;
      if (h.component < 0 || h.component > 2)
        throw invalid_parameter(detail::concat("sampling_grid: histogram component = ", h.component,
                                               " is outside the allowed range [0, 2]"));
      if (h.bins == 0)
        throw invalid_parameter("sampling_grid: histogram bins = 0; allowed range [1, inf)");
      detail::require_in_range("sampling_grid: histogram high", h.high, h.low, detail::bound::open,
                               detail::infinity, detail::bound::open);
    }
    reset();
  }

  /// Starts a new window.
  void reset() {
    const std::size_t n = layout_.size();
    count_.assign(n, 0);
    sum_.assign(n, vec3::Zero());
    squares_.assign(n, vec3::Zero());
    solid_.assign(n, 0);
    contacts_.assign(n, 0);
    bins_.assign(histogram_ ? n * histogram_->bins : 0, 0);
    samples_ = 0;
  }

  /// Adds the current state as one sample (once per step: observe/once_per_step.hpp).
  template <class Simulation>
  void operator()(const Simulation& sim) {
    if (!once_.first(sim.steps())) return;
    ++samples_;
    cell_of_slot_.assign(sim.size(), none);
    for (const particle_id p : sim.particles()) {
      const vec3& x = sim.position(p);
      const auto cell = layout_.cell_of(x);
      if (!cell) continue;
      cell_of_slot_[sim.slot_of(p)] = *cell;
      const vec3 c = layout_.components(x, sim.velocity(p));
      count_[*cell] += 1;
      sum_[*cell] += c;
      squares_[*cell] += c.cwiseProduct(c);
      solid_[*cell] += body_volume(sim, p);
      if (histogram_) {
        const auto& h = *histogram_;
        const double u = (c[h.component] - h.low) / (h.high - h.low);
        const auto bin = static_cast<std::size_t>(std::clamp(
            std::floor(u * static_cast<double>(h.bins)), 0.0, static_cast<double>(h.bins - 1)));
        bins_[*cell * h.bins + bin] += 1;
      }
    }
    sim.for_each_contact([&](const auto& contact) {
      const auto add = [&](particle_id p) {
        if (const std::size_t cell = cell_of_slot_[sim.slot_of(p)]; cell != none)
          contacts_[cell] += 1;
      };
      add(contact.particle_i);
      if (!contact.on_wall()) add(contact.particle_j);
    });
  }

  const Layout& layout() const noexcept { return layout_; }
  std::size_t cells() const noexcept { return layout_.size(); }
  std::size_t samples() const noexcept { return samples_; }
  const std::optional<component_histogram>& histogram() const noexcept { return histogram_; }

  /// Writes or reads the window's sums (checkpoints: core/archive.hpp); the layout and the
  /// histogram's bins are the program's, and must match.
  template <class Archive>
  void persist(Archive& a) {
    a(count_, sum_, squares_, solid_, contacts_, bins_, samples_, once_);
    const std::size_t n = layout_.size(), bins = histogram_ ? n * histogram_->bins : 0;
    a.require(count_.size() == n && sum_.size() == n && squares_.size() == n &&
                  solid_.size() == n && contacts_.size() == n && bins_.size() == bins,
              "a sampling grid's sums do not match its cells and bins");
  }

  cell_statistics statistics(std::size_t cell) const {
    if (cell >= cells())
      throw invalid_parameter(detail::concat("sampling_grid: cell ", cell,
                                             " is outside the allowed range [0, ", cells(), ")"));
    cell_statistics s;
    const double samples = static_cast<double>(samples_);
    const double n = count_[cell];
    if (samples_ > 0) {
      s.particles = n / samples;
      s.solid_fraction = solid_[cell] / (samples * layout_.volume(cell));
    }
    if (n > 0) {
      s.mean_velocity = sum_[cell] / n;
      s.velocity_deviation = (squares_[cell] / n - s.mean_velocity.cwiseProduct(s.mean_velocity))
                                 .cwiseMax(0)
                                 .cwiseSqrt();
      s.coordination = contacts_[cell] / n;
    }
    if (histogram_) {
      s.histogram.assign(histogram_->bins, 0);
      for (std::size_t b = 0; b < histogram_->bins; ++b)
        s.histogram[b] = n > 0 ? bins_[cell * histogram_->bins + b] / n : 0;
    }
    return s;
  }

 private:
  static constexpr std::size_t none = static_cast<std::size_t>(-1);
  Layout layout_;
  std::optional<component_histogram> histogram_;
  std::vector<double> count_, solid_, contacts_, bins_;
  std::vector<vec3> sum_, squares_;
  std::vector<std::size_t> cell_of_slot_;
  std::size_t samples_ = 0;
  once_per_step once_;
};

}  // namespace pebble
