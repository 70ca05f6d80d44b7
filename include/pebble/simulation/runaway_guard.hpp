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
// element would make it plus the fastest spin then and the fastest wall's. It holds the limits;
// the bodies, walls and neighbour tracker are given to it.
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/detail/particle_numbering.hpp>
#include <pebble/simulation/failure_reports.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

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

  /// Whether the fused pass's report (or the tracker's measurement) found a body beyond a limit.
  template <class Report>
  bool exceeded(const Report& r) const noexcept {
    return r.largest_speed2 > speed_limit_ * speed_limit_ ||
           r.largest_spin2 > spin_limit_ * spin_limit_;
  }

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

  /// Writes or reads the scales and limits (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(factor_, initial_speed_, initial_spin_, release_speed_, fall2_, wall_speed_, wall_spin_,
      smallest_, creep_, speed_limit_, spin_limit_);
  }

 private:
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
};

}  // namespace pebble::detail
