#pragma once
// The guard against speeds that grow without bound while nothing overlaps deeply: a step past
// the stability limit of the integrator or of a rolling model feeds a little energy into the
// bodies every step (a Hookean bed at 5 times the Rayleigh step under symplectic Euler gains
// hundreds of times its energy; viscous rolling past its limit spins bodies up to 1e155 rad/s),
// and the overlap limit never trips. No body can move faster than what the scene gives it: its
// fastest body at the last change of the scene or its velocities, the release of the contact
// springs then, a fall across the scene's extent, and twice the surface speed of its fastest
// wall since then (a bounce off it). The guard stops the run when a body moves `factor` times
// faster than that, or spins `factor` times faster than that speed rolling on its smallest
// element would make it plus the fastest spin then and the fastest wall's. Such growth takes
// many steps, so the bodies are checked every check_interval evaluations: a sixteenth of a
// pass over the velocities per step, the runaway stopped at most 15 steps later. It holds the
// limits; the bodies, walls and neighbour tracker are given to it.
#include <pebble/core/error.hpp>
#include <pebble/core/index_range.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/detail/particle_numbering.hpp>
#include <pebble/simulation/failure_reports.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace pebble::detail {

class runaway_guard {
 public:
  /// How many times the scene's own speed scale a body may reach before the run stops, unless
  /// set otherwise (simulation::runaway_factor).
  static constexpr double default_factor = 10;

  void factor(double f) noexcept {
    factor_ = f;
    update();
  }
  double factor() const noexcept { return factor_; }

  /// The velocities were set (a scene change, set_velocity): the fastest body and spin now;
  /// the walls' speeds are watched afresh.
  template <class Bodies>
  void restart(const Bodies& bodies) noexcept {
    initial_speed_ = initial_spin_ = wall_speed_ = wall_spin_ = 0;
    for (std::uint32_t b = 0; b < bodies.size(); ++b) {
      initial_speed_ = std::max(initial_speed_, bodies.velocity[b].norm());
      initial_spin_ = std::max(initial_spin_, bodies.angular_velocity_of(b).norm());
    }
    update();
  }
  /// The contacts were surveyed after a scene change: the fastest speed their springs' energy
  /// can give [m/s].
  void release(double speed) noexcept {
    release_speed_ = speed;
    update();
  }

  /// At a list build: the scene's extent (the elements' box, grown by the tracker's margin) for
  /// the fall under `gravity`, and its smallest element. A scene where every speed scale is
  /// zero can move nothing; its limits are the speed and spin that carry the smallest element
  /// a millionth of its radius in a `time_step`, far below anything a scene that moves reaches.
  template <class Bodies, class Tracker>
  void bound(const Bodies& bodies, const Tracker& tracker, const vec3& gravity,
             double time_step) noexcept {
    fall2_ = 2 * gravity.norm() * 2 * tracker.reach_from(tracker.box_centre());
    smallest_ = std::numeric_limits<double>::infinity();
    for (const double r : bodies.element_radii()) smallest_ = std::min(smallest_, r);
    creep_ = 1e-6 / time_step;
    update();
  }

  /// Every evaluation: the walls' fastest surface speed (a servo's at its largest) and spin
  /// within the scene's extent; the limits grow with the fastest seen since the last restart
  /// (a body keeps the speed a wall gave it after the wall slows down).
  template <class Walls, class Tracker>
  void watch(const Walls& walls, const Tracker& tracker) noexcept {
    const vec3 centre = tracker.box_centre();
    const double reach = tracker.reach_from(centre);
    double speed = 0, spin = 0;
    walls.for_each_set([&](const auto& set) {
      for (std::size_t w = 0; w < set.walls.size(); ++w) {
        if (set.removed[w] || !set.enabled[w]) continue;
        const double turning = set.angular_velocity(w).norm();
        spin = std::max(spin, turning);
        speed = std::max(speed, set.velocity_at(w, centre).norm() +
                                    set.drive[w].fastest_translation() + turning * reach);
      }
    });
    if (speed <= wall_speed_ && spin <= wall_spin_) return;
    wall_speed_ = std::max(wall_speed_, speed);
    wall_spin_ = std::max(wall_spin_, spin);
    update();
  }

  double speed_limit() const noexcept { return speed_limit_; }
  double spin_limit() const noexcept { return spin_limit_; }

  /// Evaluations between two checks of the bodies.
  static constexpr std::uint32_t check_interval = 16;

  /// Every evaluation: every check_interval-th, stops the run if a body moves or spins beyond
  /// its limit. Each thread of `work` looks at an even share of the bodies (those whose
  /// velocities its cache holds). The spins are those the last move stored (a clump's, derived
  /// from its angular momentum then, may trail the kick after it by half a step; growth
  /// without bound does not hide in half a step).
  template <class Bodies, class Work>
  void check(const Bodies& bodies, Work& work, const particle_numbering& numbering, run_position at,
             double time_step) {
    if (++since_check_ < check_interval) return;
    since_check_ = 0;
    const double speed2 = speed_limit_ * speed_limit_, spin2 = spin_limit_ * spin_limit_;
    const auto count = static_cast<std::uint32_t>(bodies.size());
    beyond_.assign(work.threads(), 0);
    auto look = [&](unsigned t) {
      const index_range r = share_of(count, work.threads(), t);
      for (std::uint32_t b = r.first; b < r.last; ++b)
        if (bodies.velocity[b].squaredNorm() > speed2 ||
            bodies.angular_velocity[b].squaredNorm() > spin2)
          beyond_[t] = 1;
    };
    work.in_parallel(look);
    for (const char found : beyond_)
      if (found) report(bodies, numbering, at, time_step);
  }

  /// Writes or reads the scales the limits derive from (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(factor_, initial_speed_, initial_spin_, release_speed_, fall2_, wall_speed_, wall_spin_,
      smallest_, creep_, since_check_);
    if constexpr (Archive::loading) update();
  }

 private:
  /// Names the body furthest beyond its limit and stops the run.
  template <class Bodies>
  [[noreturn]] void report(const Bodies& bodies, const particle_numbering& numbering,
                           run_position at, double time_step) const {
    std::uint32_t worst = 0;
    double beyond = 0;
    for (std::uint32_t b = 0; b < bodies.size(); ++b) {
      const double ratio = std::max(bodies.velocity[b].norm() / speed_limit_,
                                    bodies.angular_velocity_of(b).norm() / spin_limit_);
      if (ratio > beyond) {
        beyond = ratio;
        worst = b;
      }
    }
    throw simulation_error(concat(
        "runaway speed at step ", at.step, " (t = ", at.time, " s): particle #",
        numbering.particle_at(worst), " moves at ", bodies.velocity[worst].norm(),
        " m/s and spins at ", bodies.angular_velocity_of(worst).norm(), " rad/s, above the limits ",
        speed_limit_, " m/s and ", spin_limit_, " rad/s (", factor_,
        " times what the scene can give a body: its speeds when they were set, the release of its "
        "contact springs, a fall across it and its walls' speed); energy grows without a deep "
        "overlap, so the time step ",
        time_step,
        " s is probably past the stability limit of the integrator or the rolling model "
        "(simulation::runaway_factor sets the factor)"));
  }

  void update() noexcept {
    const double speed =
        std::sqrt(initial_speed_ * initial_speed_ + release_speed_ * release_speed_ + fall2_ +
                  4 * wall_speed_ * wall_speed_);
    speed_limit_ = std::max(factor_ * speed, creep_ * smallest_);
    spin_limit_ = std::max(factor_ * (initial_spin_ + wall_spin_ + speed / smallest_), creep_);
    if (!std::isfinite(speed_limit_) || !std::isfinite(spin_limit_) || smallest_ == 0)
      speed_limit_ = spin_limit_ = std::numeric_limits<double>::infinity();
  }

  double factor_ = default_factor;
  double initial_speed_ = 0, initial_spin_ = 0, release_speed_ = 0;
  double fall2_ = 0;  ///< 2 |g| times the scene's extent [m^2/s^2]
  double wall_speed_ = 0, wall_spin_ = 0;
  double smallest_ = std::numeric_limits<double>::infinity(), creep_ = 0;
  double speed_limit_ = std::numeric_limits<double>::infinity();
  double spin_limit_ = std::numeric_limits<double>::infinity();
  std::uint32_t since_check_ = 0;  ///< evaluations since the last check
  std::vector<char> beyond_;       ///< per thread: it found a body beyond a limit
};

}  // namespace pebble::detail
