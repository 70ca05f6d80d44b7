#pragma once
// The energy ledger (compile-time switch Config::energy_ledger): the work done on the bodies by
// each load mechanism, accounted kick by kick. A kick of duration h changes a body's kinetic
// energy by exactly h (F . v_mean + T . w_mean), with v_mean the mean of the velocities before
// and after the kick; summing that split by mechanism makes the ledger balance the kinetic
// energy to round-off, whatever the time step. docs/physics/energy.md.
#include <pebble/core/vec3.hpp>

#include <cstdint>
#include <limits>
#include <vector>

namespace pebble {

struct energy_ledger {
  double gravity_work = 0;         ///< work of gravity [J]
  double wall_work = 0;            ///< work of moving walls (zero for static ones) [J]
  double normal_elastic_work = 0;  ///< work of the elastic part of normal forces [J]
  double normal_damping = 0;   ///< energy taken by normal damping and the no-attraction clamp [J]
  double tangential_work = 0;  ///< work of tangential forces: spring, damping, sliding [J]
  double rolling_work = 0;     ///< work of rolling torques [J]
  /// Change of rotational kinetic energy while clumps turn between kicks: zero for spheres and
  /// for an exact free rotation, otherwise the energy error of the rotation scheme [J].
  double rotation_drift = 0;

  /// All the work done on the bodies: equals the change in kinetic energy since the start.
  double total_work() const noexcept {
    return gravity_work + wall_work + normal_elastic_work - normal_damping + tangential_work +
           rolling_work + rotation_drift;
  }
};

namespace detail {

/// One touching contact as the last load evaluation saw it.
struct contact_record {
  static constexpr std::uint32_t wall = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t body_i;
  std::uint32_t body_j;  ///< `wall` for a wall contact
  vec3 point;            ///< contact point x_c
  vec3 normal;
  vec3 wall_velocity;     ///< velocity of the wall's material point at x_c (wall contacts)
  double normal_force;    ///< F_n after the clamp
  double normal_elastic;  ///< elastic part of F_n
  vec3 tangential;        ///< F_t on i
  vec3 rolling_i, rolling_j;
};

template <bool Enabled>
class ledger_recorder {
 public:
  static constexpr bool enabled = true;

  /// Starts a load evaluation whose contacts `lanes` threads record, each in its own lane.
  void clear_records(unsigned lanes) {
    records_.resize(lanes);
    for (auto& lane : records_) lane.clear();
  }
  void record(unsigned lane, const contact_record& r) { records_[lane].push_back(r); }

  /// Adds the work of the kick of duration h just applied to `bodies` with their current loads.
  template <class Bodies>
  void account_kick(const Bodies& b, const vec3& gravity, double h) {
    const std::size_t n = b.size();
    mean_v_.resize(n);
    mean_w_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      mean_v_[i] = b.velocity[i] - 0.5 * h * (gravity + b.inverse_mass[i] * b.force[i]);
      mean_w_[i] = b.mean_angular_velocity(static_cast<std::uint32_t>(i), h);
      totals_.gravity_work += h * gravity.dot(mean_v_[i]) / b.inverse_mass[i];
    }
    for (const auto& lane : records_)
      for (const contact_record& r : lane) account_contact(b, r, h);
  }

  void add_rotation_drift(double energy) noexcept { totals_.rotation_drift += energy; }
  const energy_ledger& totals() const noexcept { return totals_; }

  /// Writes or reads the totals and the last evaluation's contacts, which the next kick
  /// accounts (checkpoints: core/archive.hpp).
  template <class Archive>
  void persist(Archive& a) {
    a(totals_, records_);
  }
  void reset_totals() noexcept { totals_ = {}; }

 private:
  template <class Bodies>
  void account_contact(const Bodies& b, const contact_record& r, double h) {
    const bool on_wall = r.body_j == contact_record::wall;
    const vec3 u_i = material_velocity(b, r.body_i, r.point);
    const vec3 u_j = on_wall ? r.wall_velocity : material_velocity(b, r.body_j, r.point);
    const vec3 v = u_i - u_j;
    const double vn = v.dot(r.normal);
    const vec3 force_on_i = r.tangential - r.normal_force * r.normal;
    totals_.normal_elastic_work -= h * r.normal_elastic * vn;
    totals_.normal_damping += h * (r.normal_force - r.normal_elastic) * vn;
    totals_.tangential_work += h * r.tangential.dot(v - vn * r.normal);
    totals_.rolling_work += h * r.rolling_i.dot(mean_w_[r.body_i]);
    if (on_wall)
      totals_.wall_work += h * force_on_i.dot(u_j);
    else
      totals_.rolling_work += h * r.rolling_j.dot(mean_w_[r.body_j]);
  }

  template <class Bodies>
  vec3 material_velocity(const Bodies& b, std::uint32_t body, const vec3& point) const {
    return mean_v_[body] + mean_w_[body].cross(point - b.position[body]);
  }

  std::vector<std::vector<contact_record>> records_;  // one lane per thread
  std::vector<vec3> mean_v_, mean_w_;
  energy_ledger totals_;
};

template <>
class ledger_recorder<false> {
 public:
  static constexpr bool enabled = false;
  void clear_records(unsigned) noexcept {}
  template <class Bodies>
  void account_kick(const Bodies&, const vec3&, double) noexcept {}
  void add_rotation_drift(double) noexcept {}
};

}  // namespace detail
}  // namespace pebble
