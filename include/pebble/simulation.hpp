#pragma once
// The simulator composed from a policy bundle: the scene, the settings, running and the state's
// accessors. One time step is the integrator's sequence of kicks, drifts and load evaluations
// (simulation/system.hpp); a load evaluation is a neighbour check (neighbor_tracker.hpp), then
// the contact pass (contact_pass.hpp) shared out between threads (work_split.hpp). This class
// owns those parts and passes each what it needs; none of them knows this class.
#include <pebble/config.hpp>
#include <pebble/core/error.hpp>
#include <pebble/core/index_range.hpp>
#include <pebble/core/inline.hpp>
#include <pebble/core/materials.hpp>
#include <pebble/core/pair_table.hpp>
#include <pebble/core/particle_id.hpp>
#include <pebble/core/removed_particles.hpp>
#include <pebble/core/time_step.hpp>
#include <pebble/detail/config_check.hpp>
#include <pebble/detail/contact_kernel.hpp>
#include <pebble/detail/particle_numbering.hpp>
#include <pebble/detail/wall_store.hpp>
#include <pebble/observe/energy_ledger.hpp>
#include <pebble/observe/scheduled.hpp>
#include <pebble/simulation/contact_pass.hpp>
#include <pebble/simulation/estimates.hpp>
#include <pebble/simulation/failure_reports.hpp>
#include <pebble/simulation/neighbor_tracker.hpp>
#include <pebble/simulation/overlap_survey.hpp>
#include <pebble/simulation/runaway_guard.hpp>
#include <pebble/simulation/scene_checks.hpp>
#include <pebble/simulation/system.hpp>
#include <pebble/simulation/work_split.hpp>
#include <pebble/state/body_store.hpp>
#include <pebble/state/sphere_bodies.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <string>
#include <type_traits>
#include <utility>

namespace pebble {

/// One touching contact, as for_each_contact reports it: particles by the handle `add` returned.
struct contact_view {
  static constexpr particle_id wall{detail::contact_record::wall};
  particle_id particle_i;
  particle_id particle_j;  ///< `wall` for a wall contact
  double overlap;          ///< [m]
  vec3 point;              ///< the contact point x_i + (r_i - overlap / 2) n_ij [m]
  vec3 normal;             ///< unit normal from j (or the wall) towards i
  double normal_force;     ///< F_n along `normal` on i, positive in compression [N]
  vec3 tangential_force;   ///< F_t on i [N]
  bool on_wall() const noexcept { return particle_j == wall; }
};

template <class Config>
class simulation {
  static_assert(detail::check_config<Config>());

 public:
  using config = Config;
  using contact_law = typename Config::contact;
  using rolling_model = typename Config::rolling;
  using shape_type = typename Config::shape;
  using integrator = typename Config::integrator;
  using wall_kinds = typename Config::walls;
  using history_type = contact_history<contact_law, rolling_model>;
  using rotation_scheme = typename Config::rotation;
  static constexpr bool has_energy_ledger = Config::energy_ledger;
  static constexpr bool vector_contacts = Config::vector_contacts;
  static constexpr bool keeps_previous_loads = integrator::keeps_previous_loads;

  using bodies_type = state::body_store<shape_type, rotation_scheme, keeps_previous_loads>;
  static constexpr bool has_orientation = bodies_type::has_orientation;
  /// The springs advance with the drift velocities, kept apart from the evaluation velocities
  /// by integrators that predict the latter (velocity_verlet).
  static constexpr bool separate_drift = bodies_type::separate_drift;
  /// What `add` takes as the orientation of a body: the axis of an axisymmetric clump, the
  /// quaternion of a general one (spheres have none).
  using orientation_type = typename state::orientation_of<bodies_type>::type;

  /// A time step above this fraction of the Rayleigh time draws a warning.
  static constexpr double rayleigh_warning_fraction = 0.3;

  using pair_table_type = ::pebble::pair_table<contact_law, rolling_model>;

  /// Validates the policies' parameters, then derives every material pair's constants.
  explicit simulation(materials mats, contact_law contact = {}, rolling_model rolling = {})
      : materials_(std::move(mats)),
        pass_(validated(contact), validated(rolling)),
        pairs_(materials_, pass_.contact_law(), pass_.rolling_model()),
        checks_(materials_.size()) {}

  // ---- scene -------------------------------------------------------------------------------

  /// Adds a sphere; returns its index. Throws invalid_parameter for a bad shape, a non-finite
  /// state, a rigid or unknown material, a material without pair parameters towards the ones
  /// already present, or a body overlapping a wall by more than overlap_limit() times its radius
  /// (the first step would stop on it).
  particle_id add(const shape_type& shape, material_id mat, const vec3& position,
                  const vec3& velocity = vec3::Zero(),
                  const vec3& angular_velocity = vec3::Zero()) requires(!has_orientation) {
    const std::string where = detail::concat("add: particle #", bodies_.size());
    const resolved_material& m =
        check_new_body(where, shape, mat, position, velocity, angular_velocity);
    detail::scene_checks::clear_of_walls(where, {{position, shape.radius}}, walls_,
                                         overlap_limit());
    bodies_.push_back(position, velocity, angular_velocity, shape.radius, shape.mass(m.density),
                      shape.moment_of_inertia(m.density), mat.index);
    return body_added(mat);
  }

  /// Adds a clump at `position` (its centre of mass) with `orientation`: the unit axis of an
  /// axisymmetric clump (normalised here), or the rotation from the body (principal) frame to
  /// space of a general one. Clumps of equal shape share one description. Throws
  /// invalid_parameter as for spheres, for a zero or non-finite orientation, and for an element
  /// overlapping a wall by more than overlap_limit() times its radius.
  particle_id add(const shape_type& shape, material_id mat, const vec3& position,
                  const orientation_type& orientation, const vec3& velocity = vec3::Zero(),
                  const vec3& angular_velocity = vec3::Zero()) requires has_orientation {
    const std::string where =
        detail::concat("add: ", shape_type::name, " '", shape.type_name(), "' #", bodies_.size());
    const resolved_material& m =
        check_new_body(where, shape, mat, position, velocity, angular_velocity);
    const orientation_type turned = bodies_type::normalised_orientation(where, orientation);
    detail::scene_checks::clear_of_walls(
        where, bodies_type::element_spheres(shape, position, turned), walls_, overlap_limit());
    const std::uint32_t cls = bodies_.intern(shape, mat.index, m.density);
    bodies_.push_back(cls, position, turned, velocity, angular_velocity);
    return body_added(mat);
  }

  /// Removes, between steps, the particles p for which leaves(sim, p) is true (sim const);
  /// returns how many and their mass. The others keep their numbers, and their contacts keep
  /// their histories; a removed particle's number is refused from then on and not given out
  /// again. The loads are re-evaluated before the next step.
  template <class Leaves>
  removed_particles remove_particles(Leaves&& leaves) {
    removed_particles out;
    std::vector<std::uint32_t> kept;
    kept.reserve(bodies_.size());
    for (std::uint32_t slot = 0; slot < bodies_.size(); ++slot) {
      if (leaves(std::as_const(*this), particle_id{numbering_.particle_at(slot)})) {
        ++out.count;
        out.mass += bodies_.mass(slot);
      } else {
        kept.push_back(slot);
      }
    }
    if (out.count == 0) return out;
    gather_pending_spills();  // spills name bodies by slot
    neighbors_.keep_only(bodies_, walls_, numbering_, kept);
    work_.forget_work();
    scene_changed();
    return out;
  }
  /// Removes particle i (see remove_particles).
  void remove(particle_id i) {
    checked(i);
    remove_particles([i](const simulation&, particle_id p) { return p == i; });
  }

  /// Adds a wall of a kind listed in Config::walls, made of `mat` (which may be rigid).
  template <class Kind>
  wall_id<Kind> add_wall(Kind wall, material_id mat) {
    static_assert(wall_store::template lists<Kind>,
                  "this wall kind is not listed in the config's pebble::walls<...>");
    auto& set = walls_.template get<Kind>();
    const std::string where = detail::concat("add_wall: ", Kind::name, " #", set.walls.size());
    wall.prepare(where);
    checks_.new_wall(where, mat, materials_, pairs_);
    require_clear_of("add_wall: ", wall, set.walls.size());
    set.add(std::move(wall), mat.index);
    checks_.wall_uses(mat);
    scene_changed();
    return {static_cast<std::uint32_t>(set.walls.size() - 1)};
  }

  void gravity(const vec3& g) {
    detail::require_finite_vector("gravity", g);
    gravity_ = g;
    pending_.speed_scale = true;
  }
  const vec3& gravity() const noexcept { return gravity_; }

  /// Sets the time step; dt must be finite and positive. A step above
  /// rayleigh_warning_fraction of the Rayleigh time draws a warning when the run starts.
  void time_step(double dt) {
    detail::require_positive("time_step", dt);
    dt_ = dt;
    pending_.time_step_check = true;
  }
  double time_step() const noexcept { return dt_; }

  /// Neighbour-list skin [m]: pairs closer than this are candidates; the list is rebuilt when an
  /// element has moved half of it. Default: 0.2 times the mean element radius.
  void skin(double s) {
    detail::require_positive("skin", s);
    neighbors_.skin(s);
  }
  double skin() const noexcept { return neighbors_.skin(); }

  /// The run stops with simulation_error when an overlap exceeds this fraction of the smaller
  /// radius of the pair (default 0.5): a contact that deep means the step is far too large.
  void overlap_limit(double fraction) {
    detail::require_in_range("overlap_limit", fraction, 0.0, detail::bound::open, 2.0,
                             detail::bound::closed);
    pass_.overlap_limit(fraction);
  }
  double overlap_limit() const noexcept { return pass_.overlap_limit(); }

  /// The run stops with simulation_error when a body moves (or spins) this many times faster
  /// than the scene can make it (default 10; simulation/runaway_guard.hpp): its speeds when
  /// they were set, the release of its contact springs, a fall across the scene and twice its
  /// walls' fastest surface speed. Infinity turns the guard off.
  void runaway_factor(double factor) {
    detail::require_in_range("runaway_factor", factor, 1.0, detail::bound::closed, detail::infinity,
                             detail::bound::closed);
    guard_.factor(factor);
  }
  double runaway_factor() const noexcept { return guard_.factor(); }

  /// Bodies are re-stored in spatial order at the first neighbour-list build and then at the
  /// first build at least `steps` steps after the last sort (default 1000; 0: never, the bodies
  /// stay in the order they were added). The order is that of the cells of the neighbour grid
  /// with the box's shortest axis fastest and its longest slowest: bodies near in space are near
  /// in memory, and the threads' shares (ranges of bodies) become slabs across the longest axis,
  /// so that the fewest contacts and cache lines cross between them. Particle indices never
  /// change; only bodies() shows the storage order (see slot_of, particle_at).
  void sort_interval(std::int64_t steps) {
    if (steps < 0)
      throw invalid_parameter(
          detail::concat("sort_interval = ", steps, " steps; allowed range [0, inf)"));
    neighbors_.sort_interval(static_cast<std::uint64_t>(steps));
  }
  std::uint64_t sort_interval() const noexcept { return neighbors_.sort_interval(); }

  /// Largest thread count threads() accepts.
  static constexpr unsigned max_threads = 256;

  /// Runs the steps on n threads (default 1: no thread is started). Each pass is cut into n
  /// shares that the threads claim as they come free: the body passes split the bodies evenly;
  /// the contact pass gives each share a range of bodies, split where the counted contact work
  /// is shared evenly, with the neighbour-list rows and wall contacts of their elements. Loads
  /// on a later share's bodies are spilled and added by the next body pass (docs/design.md,
  /// "Threads"). A run on n threads repeats bit for bit; it equals the single-threaded one up
  /// to the order of floating-point additions. Throws invalid_parameter for n outside
  /// [1, max_threads].
  void threads(unsigned n) {
    if (n < 1 || n > max_threads)
      throw invalid_parameter(
          detail::concat("threads: ", n, " is outside the allowed range [1, ", max_threads, "]"));
    if (n == work_.threads()) return;
    work_.resize(n);
    share_work();
  }
  unsigned threads() const noexcept { return work_.threads(); }

  /// Where warnings go; the default writes them to std::cerr.
  void on_warning(std::function<void(const std::string&)> handler) { warn_ = std::move(handler); }

  // ---- time-step estimates ---------------------------------------------------------------

  /// Smallest Rayleigh time over all element spheres [s].
  double rayleigh_time_step() const {
    require_bodies("rayleigh_time_step");
    return detail::smallest_rayleigh_time(bodies_, materials_);
  }

  /// Shortest undamped Hertz contact time at approach speed `speed` over the pairs the scene can
  /// form (the smallest element of each material against each other one and against each wall;
  /// the masses are those of the elements' bodies) [s].
  double hertz_contact_time(double speed) const {
    detail::require_positive("hertz_contact_time: speed", speed);
    require_bodies("hertz_contact_time");
    return detail::shortest_hertz_contact(bodies_, materials_, walls_, speed);
  }

  // ---- running ---------------------------------------------------------------------------

  /// Advances one time step.
  void step() { step(1); }

  /// Advances `count` time steps: the same as count calls of step(), to the bit, and faster
  /// where the integrator corrects its last kick after each evaluation (velocity Verlet): each
  /// correction is taken in one pass with the next step's first kick and drift, instead of a
  /// pass of its own (simulation/system.hpp). The velocities are those of step() again when it
  /// returns, or when it throws.
  void step(std::uint64_t count) {
    steps_while(count, [] { return true; });
  }

  /// Advances by `duration` (rounded to whole steps), calling each observer with the simulation
  /// before the first step and after every step; see pebble::every. An observer that takes the
  /// simulation by non-const reference may change the scene (open a gate, remove or insert
  /// particles, start a motion); the change takes effect from the next step. When every
  /// observer says when it is next due (observe/scheduled.hpp: every, at, progress_line and
  /// io::checkpoints do), the steps between their calls are taken as step(n) takes them, and
  /// observers not due are not called.
  template <class... Observers>
  void run(double duration, Observers&&... observers) {
    prepare();
    const std::uint64_t count = steps_in("run: duration", duration);
    (notify(observers), ...);
    if constexpr ((scheduled_observer<Observers, simulation> && ...)) {
      for (std::uint64_t k = 0; k < count;) {
        k += steps_while(count - k, [&] { return !(std::as_const(observers).due(*this) || ...); });
        ((observers.due(std::as_const(*this)) ? notify(observers) : void()), ...);
      }
    } else {
      for (std::uint64_t k = 0; k < count; ++k) {
        step();
        (notify(observers), ...);
      }
    }
  }

  /// Steps until done(sim) is true (asked before the first step and after every step) or until
  /// `longest` [s] has passed, calling each observer as run() does; returns whether done(sim)
  /// became true (run control: "until the bed is at rest, at most 2 s").
  template <class Done, class... Observers>
  bool run_until(Done&& done, double longest, Observers&&... observers) {
    prepare();
    const std::uint64_t count = steps_in("run_until: longest", longest);
    (notify(observers), ...);
    if (done(std::as_const(*this))) return true;
    for (std::uint64_t k = 0; k < count; ++k) {
      step();
      (notify(observers), ...);
      if (done(std::as_const(*this))) return true;
    }
    return false;
  }

  /// Computes the loads of the current state (what force() and torque() report, and what the
  /// next step starts from) without advancing anything: contact histories are read, not
  /// changed. Between steps the loads are otherwise those of the last evaluation, taken at the
  /// velocities of that evaluation; a set_velocity changes them only from the next evaluation
  /// on. A time step must be set (plastic damping and bounded rolling torques depend on it).
  void update_loads() {
    pending_.loads = true;
    prepare();
  }

  // ---- state -----------------------------------------------------------------------------

  std::size_t size() const noexcept { return bodies_.size(); }
  /// The handles of the particles present, in the order they were added.
  particle_range particles() const noexcept {
    const auto& present = numbering_.present_particles();
    return particle_range(present.data(), present.data() + present.size());
  }
  /// Whether particle i is present (it was added and not removed).
  bool contains(particle_id i) const noexcept { return numbering_.present(i.index); }
  double time() const noexcept { return time_; }
  std::uint64_t steps() const noexcept { return steps_; }

  const vec3& position(particle_id i) const { return bodies_.position[checked(i)]; }
  const vec3& velocity(particle_id i) const { return bodies_.velocity[checked(i)]; }
  vec3 angular_velocity(particle_id i) const { return bodies_.angular_velocity_of(checked(i)); }
  /// Contact force on body i from the last load evaluation (gravity not included) [N].
  const vec3& force(particle_id i) const { return bodies_.force[checked(i)]; }
  /// Contact torque on body i about its centre from the last load evaluation [N m].
  const vec3& torque(particle_id i) const { return bodies_.torque[checked(i)]; }
  /// Radius of sphere i.
  double radius(particle_id i) const requires(!has_orientation) {
    return bodies_.radius[checked(i)];
  }
  double mass(particle_id i) const { return bodies_.mass(checked(i)); }
  /// Moment of inertia of sphere i.
  double moment_of_inertia(particle_id i) const requires(!has_orientation) {
    return bodies_.moment_of_inertia(checked(i));
  }
  /// Orientation of clump i (axis or quaternion, as `add` takes it).
  const orientation_type& orientation(particle_id i) const requires has_orientation {
    return bodies_.orientation[checked(i)];
  }
  /// Angular momentum of body i about its centre of mass [kg m^2/s].
  vec3 angular_momentum(particle_id i) const { return bodies_.spin_momentum(checked(i)); }
  material_id material_of(particle_id i) const { return {bodies_.material[checked(i)]}; }
  const materials& material_registry() const noexcept { return materials_; }
  /// The contact law's and the rolling model's constants of every material pair.
  const pair_table_type& pairs() const noexcept { return pairs_; }
  /// Read-only structure-of-arrays view of the bodies, for observers and writers, in storage
  /// order: its body s is particle particle_at(s), and the order changes when the bodies are
  /// sorted (sort_interval).
  const auto& bodies() const noexcept { return bodies_; }
  /// Where particle i is stored in bodies().
  std::uint32_t slot_of(particle_id i) const { return checked(i); }
  /// The particle stored at `slot` of bodies().
  particle_id particle_at(std::uint32_t slot) const {
    if (slot >= bodies_.size())
      throw invalid_parameter(detail::concat(
          "particle_at: slot ", slot, " is outside the allowed range [0, ", bodies_.size(), ")"));
    return {numbering_.particle_at(slot)};
  }

  // Changes between steps. None of them advances a contact history, and setting a value the
  // state already has changes nothing. A new position rebuilds the neighbour lists and
  // re-evaluates the loads (without advancing histories) before the next step; new velocities
  // take effect at the next load evaluation, inside the next step. Each restarts the ledger.

  void set_position(particle_id i, const vec3& x) {
    detail::require_finite_vector(detail::concat("set_position: particle #", i), x);
    const std::uint32_t slot = checked(i);
    if (bodies_.position[slot] == x) return;
    bodies_.set_position(slot, x);
    scene_changed();
  }
  void set_velocity(particle_id i, const vec3& v) {
    detail::require_finite_vector(detail::concat("set_velocity: particle #", i), v);
    const std::uint32_t slot = checked(i);
    if (bodies_.velocity[slot] == v) return;
    bodies_.velocity[slot] = v;
    state_changed();
  }
  void set_angular_velocity(particle_id i, const vec3& w) {
    detail::require_finite_vector(detail::concat("set_angular_velocity: particle #", i), w);
    const std::uint32_t slot = checked(i);
    if (bodies_.angular_velocity_of(slot) == w) return;
    bodies_.set_angular_velocity(slot, w);
    state_changed();
  }

  template <class Kind>
  const Kind& wall(wall_id<Kind> id) const {
    return walls_.template get<Kind>().walls[checked(id, "wall")];
  }
  /// Moves a wall as a whole by `m` from now on (wall/motion.hpp): the motion's time starts at
  /// zero and its pose at the wall's present one, replacing any earlier motion or servo. The
  /// surface velocity, and so every contact of the wall, changes at the next evaluation;
  /// nothing else does.
  template <class Kind>
  void set_wall_motion(wall_id<Kind> id, wall::motion m) {
    const std::string where = detail::concat("set_wall_motion: ", Kind::name, " #", id.index);
    m.prepare(where);
    drive_of(id, "set_wall_motion").follow(std::move(m));
    state_changed();
  }
  /// Translation at the constant velocity v from now on (zero: the wall stops), replacing any
  /// motion or servo; setting the velocity it already has changes nothing.
  template <class Kind>
  void set_wall_velocity(wall_id<Kind> id, const vec3& v) {
    const std::string where = detail::concat("set_wall_velocity: ", Kind::name, " #", id.index);
    detail::require_finite_vector(where, v);
    detail::wall_drive& drive = drive_of(id, "set_wall_velocity");
    if (drive.translates_at(v)) return;
    drive.translate_at(v);
    state_changed();
  }
  /// Drives a wall to hold a force (wall/servo.hpp) from now on, replacing any motion.
  template <class Kind>
  void set_wall_servo(wall_id<Kind> id, wall::servo s) {
    const std::string where = detail::concat("set_wall_servo: ", Kind::name, " #", id.index);
    s.prepare(where);
    drive_of(id, "set_wall_servo").hold(s);
    state_changed();
  }
  /// Changes the force a servo-held wall holds [N], >= 0, keeping its gain, speed limit and
  /// state: a stress path (cyclic or ramped loading), set between steps, e.g. from an
  /// observer. Unlike set_wall_servo it restarts nothing, so calling it every step costs
  /// nothing. Throws invalid_parameter for a negative or non-finite force, or a wall that no
  /// servo holds.
  template <class Kind>
  void set_wall_servo_target(wall_id<Kind> id, double force) {
    const std::string where = detail::concat("set_wall_servo_target: ", Kind::name, " #", id.index);
    detail::require_non_negative(where + ": force", force);
    wall::servo* held = drive_of(id, "set_wall_servo_target").servo();
    if (!held)
      throw invalid_parameter(where + ": no servo holds this wall; call set_wall_servo first");
    held->target_force = force;
  }
  /// The velocity of a wall's surface at x [m/s]: its whole-wall motion and its own (a spin, a
  /// conveyor), as its contacts see it in the next evaluation.
  template <class Kind>
  vec3 wall_velocity_at(wall_id<Kind> id, const vec3& x) const {
    return walls_.template get<Kind>().velocity_at(checked(id, "wall_velocity_at"), x);
  }
  /// Calls f(wall, id, force) for every enabled wall, kind by kind in the order of
  /// Config::walls and within a kind in the order added; force as wall_force(id).
  template <class F>
  void for_each_wall(F&& f) const {
    walls_.for_each_set([&](const auto& set) {
      using kind = typename std::decay_t<decltype(set)>::kind;
      for (std::uint32_t w = 0; w < set.walls.size(); ++w)
        if (set.enabled[w]) f(set.walls[w], wall_id<kind>{w}, set.load[w].force);
    });
  }

  /// Disables a wall (a gate that opens) or enables it again, between steps. A disabled wall
  /// touches nothing: its contacts and their histories are dropped at once, the loads are
  /// re-evaluated without it, and the lists, the checks of new particles and the output leave
  /// it out; its motion goes on and its id stays valid. Enabled again, it starts with fresh
  /// contacts; a particle whose centre would then lie behind it is refused as by add_wall.
  template <class Kind>
  void set_wall_enabled(wall_id<Kind> id, bool on) {
    auto& set = walls_.template get<Kind>();
    const std::string where = detail::concat("set_wall_enabled: ", Kind::name, " #", id.index);
    const std::uint32_t w = checked(id, "set_wall_enabled");
    if (static_cast<bool>(set.enabled[w]) == on) return;
    if (on) {
      require_clear_of(where + ": ", set.walls[w], w);
      set.enabled[w] = 1;
    } else {
      set.disable(w);
    }
    scene_changed();
  }
  template <class Kind>
  bool wall_enabled(wall_id<Kind> id) const {
    return walls_.template get<Kind>().enabled[checked(id, "wall_enabled")] != 0;
  }
  /// Removes a wall for good: it is disabled (its contacts dropped) and stops, and every later
  /// use of its id is refused; the other walls keep their ids.
  template <class Kind>
  void remove_wall(wall_id<Kind> id) {
    checked(id, "remove_wall");
    set_wall_enabled(id, false);
    auto& set = walls_.template get<Kind>();
    set.drive[id.index].translate_at(vec3::Zero());
    set.removed[id.index] = 1;
  }

  /// Total force the elements exert on a wall in the last load evaluation [N].
  template <class Kind>
  const vec3& wall_force(wall_id<Kind> id) const {
    return walls_.template get<Kind>().load[checked(id, "wall_force")].force;
  }
  /// The force on each triangle of a mesh wall in the last evaluation [N] (a contact on an edge
  /// or a corner counts on the triangle it was found on), in the mesh's triangle order.
  std::vector<vec3> wall_triangle_forces(wall_id<wall::mesh> id) const {
    const auto& set = walls_.template get<wall::mesh>();
    const std::uint32_t w = checked(id, "wall_triangle_forces");
    std::vector<vec3> forces(set.walls[w].geometry->triangles(), vec3::Zero());
    set.candidates[w].add_triangle_forces(forces);
    return forces;
  }
  /// Torque of the elements' contact forces on a wall about the point `about`, in the last load
  /// evaluation [N m]: the sum over its contacts of (x_c - about) x F, x_c the contact point (a
  /// turning base's drive torque is minus its component along the axis).
  template <class Kind>
  vec3 wall_torque(wall_id<Kind> id, const vec3& about) const {
    return walls_.template get<Kind>().torque_about(checked(id, "wall_torque"), about);
  }

  /// The work of each load mechanism since the ledger started (the first step after the scene
  /// last changed). Only with Config::energy_ledger = true.
  const energy_ledger& ledger() const noexcept requires has_energy_ledger {
    return ledger_.totals();
  }
  /// Kinetic energy when the ledger started [J].
  double ledger_initial_kinetic_energy() const noexcept requires has_energy_ledger {
    return ledger_initial_kinetic_;
  }

  /// Energy currently held by contact springs: sum of the contact law's normal and tangential
  /// elastic energies over touching contacts [J].
  std::pair<double, double> contact_elastic_energy() const {
    double normal = 0, tangential = 0;
    const contact_law& law = pass_.contact_law();
    visit_touching([&](const detail::contact_frame& f, const pair_entry& p, const history_type& h,
                       const vec3&, std::uint32_t, std::uint32_t) {
      const contact::geometry g = detail::geometry_of<separate_drift>(f, 0.0);
      normal += law.normal_energy(g, p.contact);
      tangential += law.tangential_energy(g, p.contact, h.contact);
    });
    return {normal, tangential};
  }

  /// Calls f(contact_view) for every touching contact at the current state, with its point,
  /// normal, overlap and forces as the loads of the current state have them (histories are
  /// read, not advanced).
  template <class F>
  void for_each_contact(F&& f) const {
    visit_touching([&](const detail::contact_frame& frame, const pair_entry& p,
                       const history_type& h, const vec3& point, std::uint32_t i, std::uint32_t j) {
      const detail::contact_loads loads = pass_.loads_at(frame, p, h, dt_);
      f(contact_view{{numbering_.particle_at(i)},
                     j == detail::contact_record::wall ? contact_view::wall
                                                       : particle_id{numbering_.particle_at(j)},
                     frame.overlap,
                     point,
                     -frame.normal,
                     loads.law.normal,
                     loads.law.tangential});
    });
  }

  /// History of the element pair (i, j) (elements as numbered in bodies()), or null when they
  /// are not neighbour-list candidates.
  const history_type* pair_history(std::uint32_t i, std::uint32_t j) const {
    if (i > j) std::swap(i, j);
    const auto& list = neighbors_.pairs();
    if (neighbors_.stale() || i >= list.rows()) return nullptr;
    for (std::uint32_t s = list.row_begin(i); s < list.row_end(i); ++s)
      if (list.neighbor(s) == j) return &list.history(s);
    return nullptr;
  }

  /// Number of element pairs in the neighbour list (candidates within the skin).
  std::size_t pair_candidates() const noexcept { return neighbors_.pairs().size(); }

  /// Number of neighbour-list rebuilds so far.
  std::uint64_t list_builds() const noexcept { return neighbors_.builds(); }

  // ---- checkpoints -----------------------------------------------------------------------

  /// The bundle's policies as a checkpoint records them, field by field:
  /// "contact=hertz_mindlin;rolling=rvd;shape=sphere;integrator=velocity_verlet;walls=plane;
  /// energy_ledger=0" (and rotation=... for clumps). A checkpoint loads only into a simulation
  /// whose description is the same.
  static std::string bundle_description() {
    std::string d = detail::concat("contact=", contact_law::name, ";rolling=", rolling_model::name,
                                   ";shape=", shape_type::name, ";integrator=", integrator::name);
    if constexpr (has_orientation) d += detail::concat(";rotation=", rotation_scheme::name);
    d += ";walls=" + wall_store::kind_names();
    d += detail::concat(";energy_ledger=", has_energy_ledger ? 1 : 0);
    return d;
  }

  /// Writes or reads the whole state between steps: materials and pair constants, the laws'
  /// parameters, bodies and clump types, the lists with their contact histories and reference
  /// state, the walls with their loads and motion state, the ledger, the particle numbers, the
  /// work split, the settings, the time and step count (io/checkpoint.hpp writes and reads the
  /// files). What is code stays the reader's: the walls' motion functions and mesh triangles
  /// (the reader must hold the same walls), the warning handler and the thread count. Read on
  /// the thread count that wrote it, a run continues bit for bit; on another, the work is
  /// split anew and the sums run in another order.
  template <class Archive>
  void persist(Archive& a) {
    a(materials_, pass_, pairs_, bodies_, neighbors_, walls_, ledger_, checks_, work_, guard_,
      gravity_, dt_, time_, ledger_initial_kinetic_, steps_, pending_);
    numbering_.persist(a, bodies_.size());
    if constexpr (Archive::loading) {
      const std::size_t mats = materials_.size(), elements = bodies_.element_count();
      a.require(pairs_.materials() == mats, "the pair table does not match the materials");
      for (std::uint32_t b = 0; b < bodies_.size(); ++b)
        a.require(bodies_.material[b] < mats, "a particle names a material that does not exist");
      a.require(neighbors_.stale() || (neighbors_.pairs().names_elements_below(elements) &&
                                       neighbors_.reference_positions().size() == elements),
                "the pair list names elements that do not exist");
      walls_.for_each_set([&](auto& set) {
        for (std::size_t w = 0; w < set.walls.size(); ++w)
          a.require(set.material[w] < mats && set.candidates[w].names_elements_below(elements),
                    "a wall names a material or an element that does not exist");
      });
      if (!work_.take_restored(a, static_cast<std::uint32_t>(bodies_.size()),
                               static_cast<std::uint32_t>(elements)))
        share_work();
      if (!neighbors_.stale()) count_rolling_shares();  // derived from the lists, not stored
      walls_.share_loads(threads());
    }
  }

 private:
  using wall_store = detail::wall_store<history_type, wall_kinds>;
  using pair_entry = typename pair_table_type::entry;
  using advance_report = typename bodies_type::advance_report;
  using neighbor_tracker_type = detail::neighbor_tracker<history_type, advance_report>;
  using work_split_type = detail::work_split<advance_report>;
  using ledger_type = detail::ledger_recorder<has_energy_ledger>;
  using contact_pass_type =
      detail::contact_pass<contact_law, rolling_model, shape_type::single_element, separate_drift,
                           vector_contacts>;

  template <class Policy>
  static const Policy& validated(const Policy& p) {
    p.validate();
    return p;
  }

  /// The storage slot of particle i, which must exist.
  std::uint32_t checked(particle_id i) const {
    if (!numbering_.present(i.index))
      throw invalid_parameter(i.index < numbering_.issued()
                                  ? detail::concat("particle #", i.index, " has been removed")
                                  : detail::concat("particle index ", i.index,
                                                   " is outside the allowed range [0, ",
                                                   numbering_.issued(), ")"));
    return numbering_.slot_of(i.index);
  }

  /// Wall id's index, refused (naming the function `where`) when it names no wall or a removed
  /// one.
  template <class Kind>
  std::uint32_t checked(wall_id<Kind> id, std::string_view where) const {
    return walls_.template get<Kind>().checked(id.index, where);
  }
  template <class Kind>
  detail::wall_drive& drive_of(wall_id<Kind> id, std::string_view where) {
    return walls_.template get<Kind>().drive[checked(id, where)];
  }

  /// Refuses wall #w of its kind (naming `prefix` and the particle) when an element overlaps it
  /// by more than the overlap limit.
  template <class Kind>
  void require_clear_of(const std::string& prefix, const Kind& wall, std::size_t w) const {
    const auto& ex = bodies_.element_positions();
    const auto& er = bodies_.element_radii();
    for (std::uint32_t e = 0; e < ex.size(); ++e)
      detail::scene_checks::within_overlap_limit(
          detail::concat(prefix, "particle #", numbering_.particle_at(bodies_.body_of(e))), ex[e],
          er[e], wall, w, overlap_limit());
  }

  void require_bodies(const char* what) const {
    if (bodies_.size() == 0)
      throw invalid_parameter(detail::concat(what, ": the simulation has no particles"));
  }

  /// Checks what every new body must satisfy; returns its material.
  const resolved_material& check_new_body(const std::string& where, const shape_type& shape,
                                          material_id mat, const vec3& position,
                                          const vec3& velocity,
                                          const vec3& angular_velocity) const {
    return checks_.new_body(where, shape, mat, position, velocity, angular_velocity, materials_,
                            pairs_);
  }

  particle_id body_added(material_id mat) {
    checks_.particle_uses(mat);
    scene_changed();
    return {numbering_.add()};
  }

  /// Bodies or walls were added or moved: lists and loads must be rebuilt, the ledger restarts.
  void scene_changed() noexcept {
    neighbors_.mark_stale();
    pending_.loads = true;
    pending_.time_step_check = true;
    pending_.overlap_check = true;
    state_changed();
  }
  /// Velocities changed: the ledger restarts (its balance starts from the kinetic energy), and
  /// the runaway guard takes the new speeds as its scale.
  void state_changed() noexcept {
    pending_.ledger_restart = true;
    pending_.speed_scale = true;
  }

  void warn(const std::string& message) const {
    if (warn_)
      warn_(message);
    else
      std::cerr << "pebble warning: " << message << '\n';
  }

  /// What the next step or update_loads must do first (see pending_work).
  void prepare() {
    if (!(dt_ > 0))
      throw invalid_parameter("time_step is not set; call time_step(dt) with dt in (0, inf)");
    if (pending_.time_step_check && bodies_.size() > 0) {
      const double tr = rayleigh_time_step();
      if (dt_ > rayleigh_warning_fraction * tr)
        warn(detail::concat("time_step ", dt_, " s is ", dt_ / tr, " of the Rayleigh time ", tr,
                            " s; above ", rayleigh_warning_fraction,
                            " contacts may be inaccurate or unstable"));
      pending_.time_step_check = false;
    }
    if (pending_.loads) {  // the loads of the current state, histories untouched
      if (neighbors_.stale()) rebuild_lists();
      bodies_.refresh_angular_velocities();
      evaluate_loads<false>({dt_, 0.0});
      if (pending_.overlap_check) guard_.release(survey_overlaps());
      pending_.overlap_check = false;
    }
    if (pending_.speed_scale) {
      guard_.restart(bodies_);
      if (!neighbors_.stale()) guard_.bound(bodies_, neighbors_, gravity_, dt_);
      pending_.speed_scale = false;
    }
    if (pending_.ledger_restart) {
      if constexpr (has_energy_ledger) {
        ledger_.reset_totals();
        ledger_initial_kinetic_ = detail::kinetic_energy(bodies_);
      }
      pending_.ledger_restart = false;
    }
  }

  detail::run_position now() const noexcept { return {steps_ + 1, time_}; }

  void rebuild_lists() {
    // Spills name bodies by slot: none may be pending when a sort moves the slots.
    gather_pending_spills();
    if (neighbors_.rebuild(bodies_, walls_, numbering_, steps_, work_))
      work_.forget_work();  // counted in the old order
    count_rolling_shares();
    share_work();
    guard_.bound(bodies_, neighbors_, gravity_, dt_);
  }

  /// Counts the lists' contacts per body for a rolling model whose bound they share.
  void count_rolling_shares() {
    if constexpr (rolling::uses_contact_counts<rolling_model>)
      shares_.count(bodies_, neighbors_.pairs(), walls_);
  }

  /// Surveys the touching contacts after a scene change (simulation/overlap_survey.hpp):
  /// warns about those that start deep, and returns the fastest speed any would give its pair.
  double survey_overlaps() const {
    detail::overlap_survey survey;
    const contact_law& law = pass_.contact_law();
    visit_touching([&](const detail::contact_frame& f, const pair_entry& p, const history_type&,
                       const vec3&, std::uint32_t i, std::uint32_t j) {
      survey.add(f, law.normal_energy(detail::geometry_of<separate_drift>(f, 0.0), p.contact), i,
                 j);
    });
    if (survey.found_deep()) warn(survey.warning(numbering_));
    return survey.fastest_release();
  }

  /// The whole steps of dt in `duration` (rounded), refused naming `what` when negative or more
  /// than a step counter can hold.
  std::uint64_t steps_in(const char* what, double duration) const {
    detail::require_non_negative(what, duration);
    const double steps = std::round(duration / dt_);
    constexpr double most = 4e18;  // below 2^63: the counters and llround stay exact
    if (!(steps <= most))
      throw invalid_parameter(detail::concat(what, " = ", duration, " s is ", steps, " steps of ",
                                             dt_, " s; allowed range [0, ", most, "] steps"));
    return static_cast<std::uint64_t>(steps);
  }

  /// Takes up to `most` steps, while more() holds after each: the kick correction each step
  /// ends with is left to the next step's advance (simulation/system.hpp) and taken at the end.
  /// Returns the steps taken.
  template <class More>
  std::uint64_t steps_while(std::uint64_t most, More&& more) {
    if (most == 0) return 0;
    prepare();
    auto evaluate = [this](double history_step) {
      refresh_neighbors();
      evaluate_loads<true>({dt_, history_step}, spill_gathering::with_next_body_pass);
    };
    detail::system<keeps_previous_loads, bodies_type, wall_store, neighbor_tracker_type,
                   work_split_type, ledger_type, decltype(evaluate), vector_contacts>
        moves{bodies_, walls_, neighbors_, work_, ledger_, gravity_, evaluate, true};
    std::uint64_t taken = 0;
    do {
      integrator::step(moves, dt_);
      time_ += dt_;
      ++steps_;
    } while (++taken < most && more());
    moves.settle();
    gather_pending_spills();
    return taken;
  }

  /// Calls an observer of run or run_until: with the simulation itself when it takes a
  /// non-const reference (it may change the scene), else read-only.
  template <class Observer>
  void notify(Observer& observer) {
    if constexpr (std::is_invocable_v<Observer&, simulation&>)
      observer(*this);
    else
      observer(std::as_const(*this));
  }

  /// Rebuilds the lists when the tracker says they are due; stops the run if the state has
  /// become non-finite or a body runs away (simulation/runaway_guard.hpp).
  void refresh_neighbors() {
    using verdict = typename neighbor_tracker_type::verdict;
    const verdict v = neighbors_.check(bodies_);
    if (v == verdict::non_finite) detail::report_non_finite(bodies_, numbering_, now());
    guard_.watch(walls_, neighbors_);
    guard_.check(bodies_, work_, numbering_, now(), dt_);
    if (v == verdict::rebuild) rebuild_lists();
  }

  /// Adds the loads that the last contact pass spilled, if still pending.
  void gather_pending_spills() {
    work_.gather_pending(static_cast<std::uint32_t>(bodies_.size()), bodies_.force.data(),
                         bodies_.torque.data());
  }

  /// Splits the bodies into the shares the threads claim (simulation/work_split.hpp) and gives
  /// each share its own wall loads. Runs after every list build, every
  /// work_split::evaluations_per_split evaluations and on a change of thread count.
  void share_work() {
    work_.split(bodies_, neighbors_.pairs(), bodies_.force.data(), bodies_.torque.data());
    walls_.share_loads(threads());
  }

  /// When the loads spilled between threads are added: at once, or by the next body pass of the
  /// step, which then needs no task of its own.
  enum class spill_gathering { now, with_next_body_pass };

  /// Contact loads at the current state. With Commit the histories advance by the step's
  /// history_step; without, they are read and left as they are.
  template <bool Commit>
  void evaluate_loads(detail::load_step step, spill_gathering gathering = spill_gathering::now) {
    if (work_.split_due()) share_work();
    bodies_.keep_previous_loads();
    ledger_.clear_records(threads());
    work_.contact_pass([&](auto& share, unsigned t) {
      return pass_.template evaluate_share<Commit>(share, t, step, bodies_, neighbors_.pairs(),
                                                   walls_, pairs_, shares_, ledger_);
    });
    if (gathering == spill_gathering::now) gather_pending_spills();
    walls_.gather_loads(threads());
    pending_.loads = false;
    // One thread visits all pairs before the walls; reporting the first pair violation in
    // thread order before any wall one names the contact a single thread would.
    for (const auto& share : work_.shares())
      if (share.pair_violation.found)
        detail::report_overlap(share.pair_violation, numbering_, now());
    for (const auto& share : work_.shares())
      if (share.wall_violation.found)
        detail::report_overlap(share.wall_violation, numbering_, now());
  }

  /// Calls f(frame, pair constants, history, body_i, body_j) for every touching contact at the
  /// current positions and velocities; none while the lists are stale.
  template <class F>
  void visit_touching(F&& f) const {
    if (!neighbors_.stale())
      pass_.visit_touching(bodies_, shares_, neighbors_.pairs(), walls_, pairs_, f);
  }

  /// Work the scene's changes left for the next step (or update_loads) to do first.
  struct pending_work {
    bool loads = true;            ///< re-evaluate the loads of the current state
    bool ledger_restart = true;   ///< restart the energy ledger
    bool time_step_check = true;  ///< compare the time step with the Rayleigh time
    bool overlap_check = true;    ///< look for contacts the scene change made deep
    bool speed_scale = true;      ///< the runaway guard's scale: the speeds as they are set
  };

  materials materials_;
  contact_pass_type pass_;
  pair_table_type pairs_;
  bodies_type bodies_;
  neighbor_tracker_type neighbors_;
  /// The contacts' shares of a bounded rolling model's bound, counted at each list build
  detail::rolling_shares shares_;
  [[no_unique_address]] wall_store walls_;
  [[no_unique_address]] ledger_type ledger_;
  detail::particle_numbering numbering_;  ///< particle indices against storage slots
  work_split_type work_;  ///< threads: the team (none for one thread), the shares, the spills
  detail::scene_checks checks_;
  detail::runaway_guard guard_;
  std::function<void(const std::string&)> warn_;
  vec3 gravity_ = vec3::Zero();
  double dt_ = 0;
  double time_ = 0;
  double ledger_initial_kinetic_ = 0;
  std::uint64_t steps_ = 0;
  pending_work pending_;
};

}  // namespace pebble
