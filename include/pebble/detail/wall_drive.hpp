#pragma once
// One wall's whole-body motion as the simulation runs it: the prescribed motion or the servo
// it was given last, the time since then and where along the motion the wall is. advance(h)
// returns the change of pose over the step, which the wall kind applies to its geometry
// (move(step)), and leaves the velocity field at the new time for the contacts.
#include <pebble/core/error.hpp>
#include <pebble/core/vec3.hpp>
#include <pebble/wall/motion.hpp>
#include <pebble/wall/servo.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <optional>
#include <string_view>

namespace pebble::detail {

class wall_drive {
 public:
  /// Follows `m` from now on, from the wall's present pose (m already prepared).
  void follow(wall::motion m) {
    motion_ = std::move(m);
    servo_.reset();
    constant_ = vec3::Zero();
    restart();
  }
  /// Holds the servo's force from now on, with no rotation (s already prepared).
  void hold(const wall::servo& s) {
    motion_ = {};
    servo_ = s;
    constant_ = vec3::Zero();
    restart();
  }
  /// Translates at the constant velocity v from now on (zero: stands still).
  void translate_at(const vec3& v) {
    motion_ = {};
    servo_.reset();
    constant_ = v;
    restart();
  }
  /// The held servo, or null when the wall follows a motion or a velocity.
  wall::servo* servo() noexcept { return servo_ ? &*servo_ : nullptr; }
  /// Whether the wall already translates at v and nothing else (stands still for zero).
  bool translates_at(const vec3& v) const noexcept {
    return !servo_ && !motion_.shift && !motion_.angle && constant_ == v;
  }

  bool moving() const noexcept {
    return servo_ || motion_.shift || motion_.angle || constant_ != vec3::Zero();
  }
  /// The fastest the wall translates now: a servo's largest speed (it may reach it any step),
  /// else the speed of the motion at the current time [m/s].
  double fastest_translation() const noexcept {
    return servo_ ? servo_->max_speed : velocity_.linear.norm();
  }
  /// The velocity field of the motion at the current time (zero when not moving).
  const wall::rigid_velocity& velocity() const noexcept { return velocity_; }

  /// The change of pose over the next h [s]; `force_on_wall` is the elements' last force on the
  /// wall (a servo's input). Throws simulation_error naming the wall (its kind and index) when
  /// the motion's functions give a non-finite value.
  wall::rigid_step advance(double h, const vec3& force_on_wall, std::string_view kind,
                           std::size_t index) {
    wall::rigid_step step;
    step.pivot = motion_.pivot + offset_;
    elapsed_ += h;
    if (servo_) {
      velocity_.linear = servo_->velocity(force_on_wall);
      step.shift = h * velocity_.linear;
    } else if (!motion_.shift) {
      step.shift = h * constant_;
    } else {
      const wall::translation_value now = motion_.shift(elapsed_);
      step.shift = now.offset - start_offset_ - offset_;
      velocity_.linear = now.velocity;
    }
    offset_ += step.shift;
    if (motion_.angle) {
      const wall::profile_value now = motion_.angle(elapsed_);
      const double angle = now.value - start_angle_;
      step.turn = Eigen::AngleAxisd(angle - angle_, motion_.axis).toRotationMatrix();
      turned_ = std::abs(angle - angle_);
      angle_ = angle;
      velocity_.angular = now.rate * motion_.axis;
    }
    velocity_.pivot = motion_.pivot + offset_;
    if (!std::isfinite(offset_.sum() + angle_ + velocity_.linear.sum() + velocity_.angular.sum()))
      throw simulation_error(concat("wall ", kind, " #", index,
                                    ": its motion gave a non-finite offset, angle or "
                                    "velocity ",
                                    elapsed_, " s after it was set"));
    return step;
  }
  /// Writes or reads the motion state (checkpoints: core/archive.hpp). A motion's functions
  /// are code: the reader keeps its own, which must be of the same kind (a translation, a
  /// rotation, both or none).
  template <class Archive>
  void persist(Archive& a) {
    std::uint8_t shift = motion_.shift ? 1 : 0, angle = motion_.angle ? 1 : 0;
    const std::uint8_t own_shift = shift, own_angle = angle;
    a(shift, angle);
    if constexpr (Archive::loading)
      if (shift != own_shift || angle != own_angle)
        a.fail(concat("a wall moved with ", shift ? "a" : "no", " translation and ",
                      angle ? "a" : "no", " rotation; the simulation's wall has ",
                      own_shift ? "a" : "no", " translation and ", own_angle ? "a" : "no",
                      " rotation: set the same motion before loading"));
    a(motion_.pivot, motion_.axis, servo_, constant_, elapsed_, offset_, angle_, turned_,
      start_offset_, start_angle_, velocity_);
  }

  /// The angle turned in the last advance [rad].
  double last_turn() const noexcept { return turned_; }

 private:
  void restart() {
    elapsed_ = 0;
    offset_ = vec3::Zero();
    angle_ = turned_ = 0;
    velocity_ = {constant_};
    start_offset_ = vec3::Zero();
    start_angle_ = 0;
    if (motion_.shift) {
      const wall::translation_value start = motion_.shift(0);
      start_offset_ = start.offset;
      velocity_.linear = start.velocity;
    }
    if (motion_.angle) {
      const wall::profile_value start = motion_.angle(0);
      start_angle_ = start.value;
      velocity_.angular = start.rate * motion_.axis;
    }
    velocity_.pivot = motion_.pivot;
    if (!std::isfinite(start_offset_.sum() + start_angle_ + velocity_.linear.sum() +
                       velocity_.angular.sum()))
      throw invalid_parameter("set_wall_motion: the motion gives a non-finite value at t = 0");
  }

  wall::motion motion_;
  std::optional<wall::servo> servo_;
  vec3 constant_ = vec3::Zero();  ///< the velocity of a constant translation (set_wall_velocity)
  double elapsed_ = 0;            ///< since the motion was set [s]
  vec3 offset_ = vec3::Zero();    ///< s(t): the translation so far
  double angle_ = 0;              ///< theta(t): the rotation so far [rad]
  double turned_ = 0;             ///< |theta| change in the last step
  vec3 start_offset_ = vec3::Zero();
  double start_angle_ = 0;
  wall::rigid_velocity velocity_;
};

}  // namespace pebble::detail
