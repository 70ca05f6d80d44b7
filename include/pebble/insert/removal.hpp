#pragma once
// Particles out: criteria on a particle's centre (behind a plane, outside or inside a region of
// insert/regions.hpp), a sink observer that removes what a criterion picks while a run goes on
// (an outlet, a deletion region: LIGGGHTS's delete_atoms region, MercuryDPM's deletion
// boundary) and counts what it took, and trim() for a bed cut to a height.
#include <pebble/core/error.hpp>
#include <pebble/core/particle_id.hpp>
#include <pebble/core/removed_particles.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/wall/direction.hpp>

#include <cstdint>
#include <string_view>
#include <utility>

namespace pebble::insert {

/// Centres behind the plane through `point` with `normal`: (x - point) . n < 0.
struct below_plane {
  vec3 point = vec3::Zero();
  vec3 normal = vec3::UnitZ();
  void prepare(std::string_view where) {
    pebble::detail::require_finite_vector(pebble::detail::concat(where, ": point"), point);
    normal = wall::detail::unit_direction(pebble::detail::concat(where, ": normal"), normal);
  }
  bool removes(const vec3& centre) const noexcept { return (centre - point).dot(normal) < 0; }
};

/// Centres outside `region` (leaving a domain).
template <class Region>
struct outside {
  Region region;
  void prepare(std::string_view where) { region.prepare(where); }
  bool removes(const vec3& centre) const noexcept { return !region.holds(centre, 0); }
};

/// Centres inside `region` (a deletion region, an outlet's catch box).
template <class Region>
struct inside {
  Region region;
  void prepare(std::string_view where) { region.prepare(where); }
  bool removes(const vec3& centre) const noexcept { return region.holds(centre, 0); }
};

/// Removes the particles whose centres `criterion` picks, now.
template <class Simulation, class Criterion>
removed_particles remove_where(Simulation& sim, Criterion criterion) {
  criterion.prepare("remove_where: criterion");
  return sim.remove_particles(
      [&](const Simulation& s, particle_id p) { return criterion.removes(s.position(p)); });
}

/// An observer for run/run_until removing, every `interval` steps, the particles whose centres
/// `criterion` picks; removed() totals what it took.
template <class Criterion>
class sink {
 public:
  explicit sink(Criterion criterion, std::uint64_t interval = 1)
      : criterion_(std::move(criterion)), interval_(interval) {
    criterion_.prepare("sink: criterion");
    if (interval == 0) throw invalid_parameter("sink: interval = 0 steps; allowed range [1, inf)");
  }
  template <class Simulation>
  void operator()(Simulation& sim) {
    if (sim.steps() % interval_ != 0) return;
    removed_ += sim.remove_particles(
        [&](const Simulation& s, particle_id p) { return criterion_.removes(s.position(p)); });
  }
  const removed_particles& removed() const noexcept { return removed_; }

  /// Writes or reads the totals (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(removed_);
  }

 private:
  Criterion criterion_;
  std::uint64_t interval_;
  removed_particles removed_;
};

/// Trims a bed: removes the particles whose centres lie above `height` [m] along `up`.
template <class Simulation>
removed_particles trim(Simulation& sim, double height, vec3 up = vec3::UnitZ()) {
  pebble::detail::require_finite("trim: height", height);
  up = wall::detail::unit_direction("trim: up", up);
  return remove_where(sim, below_plane{height * up, -up});
}

}  // namespace pebble::insert
