#pragma once
// Insertion at a rate while a run goes on (a stream into a hopper or onto a belt: LIGGGHTS's
// insert/rate/region, EDEM's dynamic factory, MercuryDPM's insertion boundaries): an observer
// that, every `interval` steps from `start` to `stop`, fills its region (insert/fill.hpp) with
// what the rate has made due since the start and not yet been placed, and gives the new
// particles a velocity. What a crowded region cannot take stays due and is tried again at the
// next insertion, so the inserted total follows the rate as closely as the region allows;
// each try is bounded by the fill's attempts, never a loop.
#include <pebble/core/error.hpp>
#include <pebble/core/materials.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/insert/fill.hpp>
#include <pebble/insert/random_stream.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace pebble::insert {

/// Particles per second, or kilograms per second.
struct stream_rate {
  enum class kind { count, mass } what = kind::count;
  double amount = 0;
  static stream_rate count(double per_second) { return {kind::count, per_second}; }
  static stream_rate mass(double kilograms_per_second) {
    return {kind::mass, kilograms_per_second};
  }
};

/// When and how a stream inserts.
struct stream_schedule {
  double start = 0;                                       ///< [s]
  double stop = std::numeric_limits<double>::infinity();  ///< [s]
  std::uint64_t interval = 100;                           ///< steps between insertions, in [1, inf)
  std::size_t attempts = 1000;                            ///< per particle, as for fill
};

/// The observer; Particles is a size_distribution (spheres) or a clump_sizes<Shape>.
template <class Particles, class Region>
class stream {
 public:
  stream(Region region, Particles particles, material_id mat, stream_rate rate, std::uint64_t seed,
         vec3 velocity = vec3::Zero(), stream_schedule schedule = {})
      : region_(std::move(region)),
        particles_(std::move(particles)),
        material_(mat),
        rate_(rate),
        random_(seed),
        velocity_(velocity),
        schedule_(schedule) {
    const char* where = "stream";
    region_.prepare(pebble::detail::concat(where, ": region"));
    pebble::detail::require_positive(pebble::detail::concat(where, ": rate"), rate.amount);
    pebble::detail::require_finite_vector(pebble::detail::concat(where, ": velocity"), velocity);
    pebble::detail::require_non_negative(pebble::detail::concat(where, ": start"), schedule.start);
    pebble::detail::require_in_range(pebble::detail::concat(where, ": stop"), schedule.stop,
                                     schedule.start, pebble::detail::bound::open,
                                     pebble::detail::infinity, pebble::detail::bound::closed);
    if (schedule.interval == 0)
      throw invalid_parameter(
          pebble::detail::concat(where, ": interval = 0 steps; allowed range [1, inf)"));
  }

  template <class Simulation>
  void operator()(Simulation& sim) {
    if (sim.steps() % schedule_.interval != 0) return;
    const double t = std::min(sim.time(), schedule_.stop);
    if (t < schedule_.start) return;
    const double due =
        rate_.amount * (t - schedule_.start) - (rate_.what == stream_rate::kind::count
                                                    ? static_cast<double>(inserted_.placed)
                                                    : inserted_.mass);
    if (rate_.what == stream_rate::kind::count ? due < 1 : !(due > 0)) return;
    const fill_target target = rate_.what == stream_rate::kind::count
                                   ? fill_target::count(static_cast<std::size_t>(due))
                                   : fill_target::mass(due);
    const fill_report report =
        fill(sim, region_, particles_, material_, target, random_, schedule_.attempts);
    for (const particle_id p : report.particles) sim.set_velocity(p, velocity_);
    inserted_.placed += report.placed;
    inserted_.mass += report.mass;
    inserted_.volume += report.volume;
    if (!report.complete) ++crowded_;
  }

  /// Everything inserted so far (its `particles` is left empty).
  const fill_report& inserted() const noexcept { return inserted_; }
  /// Insertions at which the region could not take all that was due.
  std::size_t crowded() const noexcept { return crowded_; }

  /// Writes or reads what the stream has done and its random state (checkpoints:
  /// core/archive.hpp); the region, particles and schedule are the reader's.
  template <class Archive>
  void persist(Archive& a) {
    a(random_, inserted_, crowded_);
  }

 private:
  Region region_;
  Particles particles_;
  material_id material_;
  stream_rate rate_;
  random_stream random_;
  vec3 velocity_;
  stream_schedule schedule_;
  fill_report inserted_;
  std::size_t crowded_ = 0;
};

}  // namespace pebble::insert
