#pragma once
// The simulator composed from a policy bundle. One time step is the integrator's sequence of
// kicks, drifts and load evaluations; a load evaluation is: neighbour check (rebuild when an
// element has moved more than half the skin), zero loads, element-element contacts, element-wall
// contacts, each through the bundle's contact law and rolling model.
#include <pebble/config.hpp>
#include <pebble/core/error.hpp>
#include <pebble/core/index_range.hpp>
#include <pebble/core/inline.hpp>
#include <pebble/core/materials.hpp>
#include <pebble/core/pair_table.hpp>
#include <pebble/core/time_step.hpp>
#include <pebble/detail/config_check.hpp>
#include <pebble/detail/contact_kernel.hpp>
#include <pebble/detail/particle_numbering.hpp>
#include <pebble/detail/wall_store.hpp>
#include <pebble/neighbor/cell_grid.hpp>
#include <pebble/neighbor/verlet_list.hpp>
#include <pebble/observe/energy_ledger.hpp>
#include <pebble/simulation/contact_levers.hpp>
#include <pebble/simulation/estimates.hpp>
#include <pebble/simulation/scene_checks.hpp>
#include <pebble/simulation/work_split.hpp>
#include <pebble/state/body_store.hpp>
#include <pebble/state/reorder.hpp>
#include <pebble/state/sphere_bodies.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pebble {

/// One touching contact, as for_each_contact reports it: particles by the index `add` returned.
struct contact_view {
  static constexpr std::uint32_t wall = detail::contact_record::wall;
  std::uint32_t particle_i;
  std::uint32_t particle_j;  ///< `wall` for a wall contact
  double overlap;            ///< [m]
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
  using history_type = detail::contact_history<contact_law, rolling_model>;
  using rotation_scheme = typename Config::rotation;
  static constexpr bool has_energy_ledger = Config::energy_ledger;
  static constexpr bool keeps_previous_loads = integrator::keeps_previous_loads;

  using bodies_type = state::body_store<shape_type, rotation_scheme, keeps_previous_loads>;
  static constexpr bool has_orientation = bodies_type::has_orientation;
  /// The springs advance with the drift velocities, kept apart from the evaluation velocities
  /// by integrators that predict the latter (velocity_verlet).
  static constexpr bool separate_drift = bodies_type::separate_drift;
  /// What `add` takes as the orientation of a body: the axis of an axisymmetric clump, the
  /// quaternion of a general one (spheres have none).
  using orientation_type = typename detail::orientation_of<bodies_type>::type;

  /// A time step above this fraction of the Rayleigh time draws a warning.
  static constexpr double rayleigh_warning_fraction = 0.3;

  using pair_table_type = ::pebble::pair_table<contact_law, rolling_model>;

  /// Validates the policies' parameters, then derives every material pair's constants.
  explicit simulation(materials mats, contact_law contact = {}, rolling_model rolling = {})
      : materials_(std::move(mats)),
        contact_(validated(contact)),
        rolling_(validated(rolling)),
        pairs_(materials_, contact_, rolling_),
        checks_(materials_.size()) {}

  // ---- scene -------------------------------------------------------------------------------

  /// Adds a sphere; returns its index. Throws invalid_parameter for a bad shape, a non-finite
  /// state, a rigid or unknown material, a material without pair parameters towards the ones
  /// already present, or a body whose centre lies behind a wall (overlap above its radius).
  std::uint32_t add(const shape_type& shape, material_id mat, const vec3& position,
                    const vec3& velocity = vec3::Zero(),
                    const vec3& angular_velocity = vec3::Zero()) requires(!has_orientation) {
    const std::string where = detail::concat("add: particle #", bodies_.size());
    const resolved_material& m =
        check_new_body(where, shape, mat, position, velocity, angular_velocity);
    detail::scene_checks::clear_of_walls(where, {{position, shape.radius}}, walls_);
    bodies_.push_back(position, velocity, angular_velocity, shape.radius, shape.mass(m.density),
                      shape.moment_of_inertia(m.density), mat.index);
    return body_added(mat);
  }

  /// Adds a clump at `position` (its centre of mass) with `orientation`: the unit axis of an
  /// axisymmetric clump (normalised here), or the rotation from the body (principal) frame to
  /// space of a general one. Clumps of equal shape share one description. Throws
  /// invalid_parameter as for spheres, for a zero or non-finite orientation, and for an element
  /// centre behind a wall.
  std::uint32_t add(const shape_type& shape, material_id mat, const vec3& position,
                    const orientation_type& orientation, const vec3& velocity = vec3::Zero(),
                    const vec3& angular_velocity = vec3::Zero()) requires has_orientation {
    const std::string where =
        detail::concat("add: ", shape_type::name, " '", shape.type_name(), "' #", bodies_.size());
    const resolved_material& m =
        check_new_body(where, shape, mat, position, velocity, angular_velocity);
    const orientation_type turned = bodies_type::normalised_orientation(where, orientation);
    detail::scene_checks::clear_of_walls(
        where, bodies_type::element_spheres(shape, position, turned), walls_);
    const std::uint32_t cls = bodies_.intern(shape, mat.index, m.density);
    bodies_.push_back(cls, position, turned, velocity, angular_velocity);
    return body_added(mat);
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
    const auto& ex = bodies_.element_positions();
    const auto& er = bodies_.element_radii();
    for (std::uint32_t e = 0; e < ex.size(); ++e)
      detail::scene_checks::not_behind(
          detail::concat("add_wall: particle #", numbering_.particle_at(bodies_.body_of(e))), ex[e],
          er[e], wall, set.walls.size());
    set.walls.push_back(wall);
    set.material.push_back(mat.index);
    set.force.push_back(vec3::Zero());
    set.candidates.emplace_back();
    checks_.wall_uses(mat);
    scene_changed();
    return {static_cast<std::uint32_t>(set.walls.size() - 1)};
  }

  void gravity(const vec3& g) {
    detail::require_finite_vector("gravity", g);
    gravity_ = g;
  }
  const vec3& gravity() const noexcept { return gravity_; }

  /// Sets the time step; dt must be finite and positive. A step above
  /// rayleigh_warning_fraction of the Rayleigh time draws a warning when the run starts.
  void time_step(double dt) {
    detail::require_positive("time_step", dt);
    dt_ = dt;
    step_checked_ = false;
  }
  double time_step() const noexcept { return dt_; }

  /// Neighbour-list skin [m]: pairs closer than this are candidates; the list is rebuilt when an
  /// element has moved half of it. Default: 0.2 times the mean element radius.
  void skin(double s) {
    detail::require_positive("skin", s);
    skin_ = s;
    lists_stale_ = true;
  }
  double skin() const noexcept { return skin_; }

  /// The run stops with simulation_error when an overlap exceeds this fraction of the smaller
  /// radius of the pair (default 0.5): a contact that deep means the step is far too large.
  void overlap_limit(double fraction) {
    detail::require_in_range("overlap_limit", fraction, 0.0, detail::bound::open, 2.0,
                             detail::bound::closed);
    overlap_limit_ = fraction;
  }

  /// Bodies are re-stored in spatial order at the first neighbour-list build and then at the
  /// first build at least `steps` steps after the last sort (default 1000; 0: never, the bodies
  /// stay in the order they were added). The order is that of the cells of the neighbour grid
  /// with the box's shortest axis fastest and its longest slowest: bodies near in space are near
  /// in memory, and the threads' shares (ranges of bodies) become slabs across the longest axis,
  /// so that the fewest contacts and cache lines cross between them. Particle indices never
  /// change; only bodies() shows the storage order (see slot_of, particle_at).
  void sort_interval(std::uint64_t steps) noexcept { sort_interval_ = steps; }
  std::uint64_t sort_interval() const noexcept { return sort_interval_; }

  /// Largest thread count threads() accepts.
  static constexpr unsigned max_threads = 256;

  /// Runs the steps on n threads (default 1: no thread is started). The body passes split the
  /// bodies evenly; the contact pass gives each thread a range of bodies, split where the
  /// measured contact time is shared evenly, with the neighbour-list rows and wall contacts of
  /// their elements. Loads on a later thread's bodies are spilled and added by the next body
  /// pass (docs/design.md, "Threads"). Results equal the single-threaded ones up to the order of
  /// floating-point additions. Throws invalid_parameter for n outside [1, max_threads].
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
  void step() {
    prepare();
    stepper s{*this, dt_};
    integrator::step(s, dt_);
    gather_pending_spills();
    time_ += dt_;
    ++steps_;
  }

  /// Advances by `duration` (rounded to whole steps), calling each observer with the simulation
  /// before the first step and after every step; see pebble::every.
  template <class... Observers>
  void run(double duration, Observers&&... observers) {
    detail::require_non_negative("run: duration", duration);
    prepare();
    const auto count = static_cast<std::uint64_t>(std::llround(duration / dt_));
    (observers(std::as_const(*this)), ...);
    for (std::uint64_t k = 0; k < count; ++k) {
      step();
      (observers(std::as_const(*this)), ...);
    }
  }

  /// Computes the loads of the current state (what force() and torque() report, and what the
  /// next step starts from) without advancing anything: contact histories are read, not
  /// changed. Between steps the loads are otherwise those of the last evaluation, taken at the
  /// velocities of that evaluation; a set_velocity changes them only from the next evaluation
  /// on. A time step must be set (plastic damping and bounded rolling torques depend on it).
  void update_loads() {
    loads_stale_ = true;
    prepare();
  }

  // ---- state -----------------------------------------------------------------------------

  std::size_t size() const noexcept { return bodies_.size(); }
  double time() const noexcept { return time_; }
  std::uint64_t steps() const noexcept { return steps_; }

  const vec3& position(std::uint32_t i) const { return bodies_.position[checked(i)]; }
  const vec3& velocity(std::uint32_t i) const { return bodies_.velocity[checked(i)]; }
  vec3 angular_velocity(std::uint32_t i) const { return bodies_.angular_velocity_of(checked(i)); }
  /// Contact force on body i from the last load evaluation (gravity not included) [N].
  const vec3& force(std::uint32_t i) const { return bodies_.force[checked(i)]; }
  /// Contact torque on body i about its centre from the last load evaluation [N m].
  const vec3& torque(std::uint32_t i) const { return bodies_.torque[checked(i)]; }
  /// Radius of sphere i.
  double radius(std::uint32_t i) const requires(!has_orientation) {
    return bodies_.radius[checked(i)];
  }
  double mass(std::uint32_t i) const { return bodies_.mass(checked(i)); }
  /// Moment of inertia of sphere i.
  double moment_of_inertia(std::uint32_t i) const requires(!has_orientation) {
    return bodies_.moment_of_inertia(checked(i));
  }
  /// Orientation of clump i (axis or quaternion, as `add` takes it).
  const orientation_type& orientation(std::uint32_t i) const requires has_orientation {
    return bodies_.orientation[checked(i)];
  }
  /// Angular momentum of body i about its centre of mass [kg m^2/s].
  vec3 angular_momentum(std::uint32_t i) const { return bodies_.spin_momentum(checked(i)); }
  material_id material_of(std::uint32_t i) const { return {bodies_.material[checked(i)]}; }
  const materials& material_registry() const noexcept { return materials_; }
  /// The contact law's and the rolling model's constants of every material pair.
  const pair_table_type& pairs() const noexcept { return pairs_; }
  /// Read-only structure-of-arrays view of the bodies, for observers and writers, in storage
  /// order: its body s is particle particle_at(s), and the order changes when the bodies are
  /// sorted (sort_interval).
  const auto& bodies() const noexcept { return bodies_; }
  /// Where particle i is stored in bodies().
  std::uint32_t slot_of(std::uint32_t i) const { return checked(i); }
  /// The particle stored at `slot` of bodies().
  std::uint32_t particle_at(std::uint32_t slot) const {
    if (slot >= bodies_.size())
      throw invalid_parameter(detail::concat(
          "particle_at: slot ", slot, " is outside the allowed range [0, ", bodies_.size(), ")"));
    return numbering_.particle_at(slot);
  }

  // Changes between steps. None of them advances a contact history, and setting a value the
  // state already has changes nothing. A new position rebuilds the neighbour lists and
  // re-evaluates the loads (without advancing histories) before the next step; new velocities
  // take effect at the next load evaluation, inside the next step. Each restarts the ledger.

  void set_position(std::uint32_t i, const vec3& x) {
    detail::require_finite_vector(detail::concat("set_position: particle #", i), x);
    const std::uint32_t slot = checked(i);
    if (bodies_.position[slot] == x) return;
    bodies_.set_position(slot, x);
    scene_changed();
  }
  void set_velocity(std::uint32_t i, const vec3& v) {
    detail::require_finite_vector(detail::concat("set_velocity: particle #", i), v);
    const std::uint32_t slot = checked(i);
    if (bodies_.velocity[slot] == v) return;
    bodies_.velocity[slot] = v;
    state_changed();
  }
  void set_angular_velocity(std::uint32_t i, const vec3& w) {
    detail::require_finite_vector(detail::concat("set_angular_velocity: particle #", i), w);
    const std::uint32_t slot = checked(i);
    if (bodies_.angular_velocity_of(slot) == w) return;
    bodies_.set_angular_velocity(slot, w);
    state_changed();
  }

  template <class Kind>
  const Kind& wall(wall_id<Kind> id) const {
    return walls_.template get<Kind>().walls.at(id.index);
  }
  /// Changes the prescribed velocity of a wall (for walls with a `velocity` member).
  template <class Kind>
  void set_wall_velocity(wall_id<Kind> id, const vec3& v) {
    detail::require_finite_vector(detail::concat("set_wall_velocity: ", Kind::name, " #", id.index),
                                  v);
    vec3& velocity = walls_.template get<Kind>().walls.at(id.index).velocity;
    if (velocity == v) return;
    velocity = v;
    state_changed();
  }
  /// Total force the elements exert on a wall in the last load evaluation [N].
  template <class Kind>
  const vec3& wall_force(wall_id<Kind> id) const {
    return walls_.template get<Kind>().force.at(id.index);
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
    visit_touching([&](const contact::geometry& g, const pair_entry& p, const history_type& h,
                       std::uint32_t, std::uint32_t) {
      normal += contact_.normal_energy(g, p.contact);
      tangential += contact_.tangential_energy(g, p.contact, h.contact);
    });
    return {normal, tangential};
  }

  /// Calls f(contact_view) for every touching contact at the current positions.
  template <class F>
  void for_each_contact(F&& f) const {
    visit_touching([&](const contact::geometry& g, const pair_entry&, const history_type&,
                       std::uint32_t i, std::uint32_t j) {
      f(contact_view{numbering_.particle_at(i),
                     j == contact_view::wall ? j : numbering_.particle_at(j), g.overlap});
    });
  }

  /// History of the element pair (i, j) (elements as numbered in bodies()), or null when they
  /// are not neighbour-list candidates.
  const history_type* pair_history(std::uint32_t i, std::uint32_t j) const {
    if (i > j) std::swap(i, j);
    if (lists_stale_ || i >= pair_list_.rows()) return nullptr;
    for (std::uint32_t s = pair_list_.row_begin(i); s < pair_list_.row_end(i); ++s)
      if (pair_list_.neighbor(s) == j) return &pair_list_.history(s);
    return nullptr;
  }

  /// Number of element pairs in the neighbour list (candidates within the skin).
  std::size_t pair_candidates() const noexcept { return pair_list_.size(); }

  /// Number of neighbour-list rebuilds so far.
  std::uint64_t list_builds() const noexcept { return list_builds_; }

 private:
  using wall_store = detail::wall_store<history_type, wall_kinds>;
  using pair_entry = typename pair_table_type::entry;

  template <class Policy>
  static const Policy& validated(const Policy& p) {
    p.validate();
    return p;
  }

  /// The moves integrators compose a step from (integrate/concept.hpp).
  struct stepper {
    simulation& s;
    double dt;  ///< the step being taken
    void kick(double h) {
      s.for_bodies([&](index_range r, unsigned) { s.bodies_.kick(h, s.gravity_, r); });
      s.ledger_.account_kick(s.bodies_, s.gravity_, h);
    }
    void drift(double h) {
      const auto turn_and_move = [&] {
        s.for_bodies([&](index_range r, unsigned) { s.bodies_.drift(h, r); });
      };
      if constexpr (has_energy_ledger && has_orientation) {
        // Turning at fixed L changes the rotational energy only by the scheme's error.
        const double before = s.rotational_energy();
        turn_and_move();
        s.ledger_.add_rotation_drift(s.rotational_energy() - before);
      } else {
        turn_and_move();
      }
      s.move_walls(h);
      s.displacement_known_ = false;
    }
    void predict(double h) requires keeps_previous_loads {
      s.for_bodies([&](index_range r, unsigned) { s.bodies_.kick(h, s.gravity_, r); });
    }
    void advance(double before, double drift_time, double after) {
      if constexpr (has_energy_ledger) {  // the ledger needs the positions of the first kick
        kick(before);
        drift(drift_time);
        if constexpr (keeps_previous_loads) predict(after);
      } else {
        s.for_bodies([&](index_range r, unsigned t) {
          s.work_.share(t).report =
              s.bodies_.advance(before, drift_time, after, s.gravity_, s.reference_positions_, r);
        });
        s.moved_ = {};
        for (const auto& share : s.work_.shares()) s.moved_.merge(share.report);
        s.move_walls(drift_time);
        s.displacement_known_ = true;
      }
    }
    /// Loads at the current state; the contact histories advance by history_step (the time
    /// since the last evaluation, over which the last drift moved the positions).
    void evaluate_loads(double history_step) {
      s.refresh_neighbors();
      s.template evaluate_loads<true>({dt, history_step}, spill_gathering::with_next_body_pass);
    }
    void correct(double h) requires keeps_previous_loads {
      s.for_bodies([&](index_range r, unsigned) { s.bodies_.kick_correction(h, r); });
      s.ledger_.account_kick(s.bodies_, s.gravity_, h);
    }
  };

  /// The storage slot of particle i, which must exist.
  std::uint32_t checked(std::uint32_t i) const {
    if (i >= bodies_.size())
      throw invalid_parameter(detail::concat(
          "particle index ", i, " is outside the allowed range [0, ", bodies_.size(), ")"));
    return numbering_.slot_of(i);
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

  std::uint32_t body_added(material_id mat) {
    checks_.particle_uses(mat);
    scene_changed();
    return numbering_.add();
  }

  /// Bodies or walls were added or moved: lists and loads must be rebuilt, the ledger restarts.
  void scene_changed() noexcept {
    lists_stale_ = true;
    loads_stale_ = true;
    state_changed();
    step_checked_ = false;
  }
  /// Velocities changed: the ledger restarts (its balance starts from the kinetic energy).
  void state_changed() noexcept { ledger_stale_ = true; }

  void warn(const std::string& message) const {
    if (warn_)
      warn_(message);
    else
      std::cerr << "pebble warning: " << message << '\n';
  }

  void prepare() {
    if (!(dt_ > 0))
      throw invalid_parameter("time_step is not set; call time_step(dt) with dt in (0, inf)");
    if (!step_checked_ && bodies_.size() > 0) {
      const double tr = rayleigh_time_step();
      if (dt_ > rayleigh_warning_fraction * tr)
        warn(detail::concat("time_step ", dt_, " s is ", dt_ / tr, " of the Rayleigh time ", tr,
                            " s; above ", rayleigh_warning_fraction,
                            " contacts may be inaccurate or unstable"));
      step_checked_ = true;
    }
    if (loads_stale_) look_at_loads();
    if (ledger_stale_) {
      if constexpr (has_energy_ledger) {
        ledger_.reset_totals();
        ledger_initial_kinetic_ = kinetic_energy();
      }
      ledger_stale_ = false;
    }
  }

  /// The loads of the current state, histories untouched (see update_loads).
  void look_at_loads() {
    if (lists_stale_) rebuild_lists();
    bodies_.refresh_angular_velocities();
    evaluate_loads<false>({dt_, 0.0});
  }

  double kinetic_energy() const noexcept {
    double e = 0;
    for (std::uint32_t i = 0; i < bodies_.size(); ++i)
      e += 0.5 * bodies_.mass(i) * bodies_.velocity[i].squaredNorm() + bodies_.rotational_energy(i);
    return e;
  }

  double rotational_energy() const noexcept {
    double e = 0;
    for (std::uint32_t i = 0; i < bodies_.size(); ++i) e += bodies_.rotational_energy(i);
    return e;
  }

  void rebuild_lists() {
    const auto& x = bodies_.element_positions();
    const auto& r = bodies_.element_radii();
    if (!(skin_ > 0)) {
      double sum = 0;
      for (double ri : r) sum += ri;
      skin_ = r.empty() ? 1.0 : 0.2 * sum / static_cast<double>(r.size());
    }
    if (sort_interval_ > 0 && bodies_.size() > 0 &&
        (!last_sort_ || steps_ - *last_sort_ >= sort_interval_))
      sort_bodies();
    pair_list_.build(
        x, r, skin_,
        [&](std::uint32_t i, std::uint32_t j) { return bodies_.body_of(i) != bodies_.body_of(j); },
        threads(), [&](auto& task) { in_parallel(task); });
    // The walls' lists (one pass over the elements each) go round the threads; each thread
    // copies its part of the reference positions.
    reference_positions_.resize(x.size());
    auto walls_and_references = [&](unsigned t) {
      unsigned wall = 0;
      walls_.for_each_set([&](auto& set) {
        for (std::size_t w = 0; w < set.walls.size(); ++w)
          if (wall++ % threads() == t) set.candidates[w].build(set.walls[w], x, r, skin_);
      });
      const index_range part = share_of(static_cast<std::uint32_t>(x.size()), threads(), t);
      std::copy(x.begin() + part.first, x.begin() + part.last,
                reference_positions_.begin() + part.first);
    };
    in_parallel(walls_and_references);
    wall_travel_ = 0;
    lists_stale_ = false;
    ++list_builds_;
    share_work();
  }

  /// Re-stores the bodies in the cell order of their centres (see sort_interval), renumbering
  /// the lists' pairs and candidates so that the build that follows keeps their histories.
  void sort_bodies() {
    // Spills name bodies by slot. Every step adds its own before it ends, so none are pending
    // at a list build; should one be, it must land before the slots move.
    gather_pending_spills();
    double largest = 0;
    for (double ri : bodies_.element_radii()) largest = std::max(largest, ri);
    neighbor::cell_grid grid;  // rare: its buffers are not worth keeping between sorts
    grid.build(bodies_.position, 2 * largest + skin_);
    const std::vector<std::uint32_t>& old_of_new = grid.cell_order();
    std::vector<std::uint32_t> element_old_of_new;
    bodies_.reorder(old_of_new, element_old_of_new);
    const std::vector<std::uint32_t> new_of_old = state::inverse(element_old_of_new);
    pair_list_.renumber(new_of_old);
    walls_.for_each_set([&](auto& set) {
      for (auto& candidates : set.candidates) candidates.renumber(new_of_old);
    });
    numbering_.reorder(old_of_new);
    work_.forget_timings();  // timed in the old order
    last_sort_ = steps_;
  }

  using overlap_violation = detail::overlap_violation;
  using load_target = detail::load_target;
  using work_share = typename detail::work_split<typename bodies_type::advance_report>::share_type;

  /// Runs task(t) for every thread t.
  template <class Task>
  void in_parallel(Task& task) {
    work_.in_parallel(task);
  }

  /// Calls f(bodies, t) on every thread t with an even share of the bodies, after adding the
  /// spills of the last contact pass if still pending (simulation/work_split.hpp).
  template <class F>
  void for_bodies(F&& f) {
    work_.for_bodies(static_cast<std::uint32_t>(bodies_.size()), bodies_.force.data(),
                     bodies_.torque.data(), f);
  }

  /// Adds the loads that the last contact pass spilled, if still pending.
  void gather_pending_spills() {
    work_.gather_pending(static_cast<std::uint32_t>(bodies_.size()), bodies_.force.data(),
                         bodies_.torque.data());
  }

  /// Splits the bodies between the threads (simulation/work_split.hpp) and sizes the walls'
  /// per-thread forces. Runs after every list build, every work_split::evaluations_per_split
  /// evaluations and on a change of thread count.
  void share_work() {
    work_.split(bodies_, pair_list_, bodies_.force.data(), bodies_.torque.data());
    walls_.for_each_set(
        [&](auto& set) { set.thread_force.assign(threads() * set.walls.size(), vec3::Zero()); });
  }

  void move_walls(double h) noexcept {
    double fastest = 0;  // a bound on every wall's travel, which is all the skin test needs
    walls_.for_each_set([&](auto& set) {
      for (auto& w : set.walls) {
        fastest = std::max(fastest, w.displacement(h));
        w.advance(h);
      }
    });
    wall_travel_ += fastest;
  }

  /// Rebuilds the lists if an element moved more than half the skin since the last build or a
  /// wall did; stops the run if the state has become non-finite. A fused advance() has already
  /// measured the displacements; otherwise they are measured here.
  void refresh_neighbors() {
    if (!displacement_known_) {
      const auto& x = bodies_.element_positions();
      moved_ = {};
      double checksum = 0;
      for (std::uint32_t e = 0; e < x.size(); ++e)
        moved_.largest_displacement2 =
            std::max(moved_.largest_displacement2, (x[e] - reference_positions_[e]).squaredNorm());
      for (std::uint32_t b = 0; b < bodies_.size(); ++b)
        checksum += bodies_.velocity[b].sum() + bodies_.angular_velocity[b].sum();
      moved_.finite = std::isfinite(checksum) && std::isfinite(moved_.largest_displacement2);
    }
    displacement_known_ = false;
    if (!moved_.finite) report_non_finite();
    if (lists_stale_ || wall_travel_ > 0.5 * skin_ ||
        moved_.largest_displacement2 > 0.25 * skin_ * skin_)
      rebuild_lists();
  }

  [[noreturn]] void report_non_finite() const {
    for (std::uint32_t b = 0; b < bodies_.size(); ++b) {
      const vec3 &x = bodies_.position[b], &v = bodies_.velocity[b],
                 &w = bodies_.angular_velocity[b];
      if (is_finite(x) && is_finite(v) && is_finite(w)) continue;
      throw simulation_error(detail::concat(
          "the state of particle #", numbering_.particle_at(b), " became non-finite at step ",
          steps_ + 1, " (t = ", time_, " s): position (", x.x(), ", ", x.y(), ", ", x.z(),
          "), velocity (", v.x(), ", ", v.y(), ", ", v.z(), "), angular velocity (", w.x(), ", ",
          w.y(), ", ", w.z(), "); the time step is probably too large for the contact stiffness"));
    }
    throw simulation_error("non-finite state without a non-finite particle");  // unreachable
  }

  void note_overlap(overlap_violation& v, std::uint32_t i, std::uint32_t j, double overlap,
                    double smaller_radius) const noexcept {
    if (v.found || overlap <= overlap_limit_ * smaller_radius) return;
    v = {true, i, j, overlap, overlap_limit_ * smaller_radius};
  }

  /// When the loads spilled between threads are added: at once, or by the next body pass of the
  /// step (for_bodies), which then needs no task of its own.
  enum class spill_gathering { now, with_next_body_pass };

  /// Contact loads at the current state. With Commit the histories advance by the step's
  /// history_step; without, they are read and left as they are.
  template <bool Commit>
  void evaluate_loads(detail::load_step step, spill_gathering gathering = spill_gathering::now) {
    if (work_.split_due()) share_work();
    bodies_.keep_previous_loads();
    ledger_.clear_records(threads());
    auto contacts = [&](unsigned t) { evaluate_contacts<Commit>(t, step); };
    in_parallel(contacts);
    work_.contact_pass_done();
    if (gathering == spill_gathering::now) gather_pending_spills();
    walls_.for_each_set([&](auto& set) {
      const std::size_t walls = set.walls.size();
      for (std::size_t w = 0; w < walls; ++w) {
        set.force[w] = set.thread_force[w];
        for (unsigned t = 1; t < threads(); ++t) set.force[w] += set.thread_force[t * walls + w];
      }
    });
    loads_stale_ = false;
    // One thread visits all pairs before the walls; reporting the first pair violation in
    // thread order before any wall one names the contact a single thread would.
    for (const work_share& share : work_.shares())
      if (share.pair_violation.found) report_overlap(share.pair_violation);
    for (const work_share& share : work_.shares())
      if (share.wall_violation.found) report_overlap(share.wall_violation);
  }

  /// Thread t's contacts: the rows and wall candidates of its elements.
  template <bool Commit>
  void evaluate_contacts(unsigned t, detail::load_step step) {
    work_share& share = work_.share(t);
    const bool timed = threads() > 1;  // the times only steer the split between threads
    const auto start =
        timed ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
    state::zero_loads(bodies_.force.data(), bodies_.torque.data(), share.bodies);
    share.spills.clear();
    share.pair_violation = share.wall_violation = {};
    const load_target out{bodies_.force.data(), bodies_.torque.data(), share.bodies.last,
                          &share.spills};
    const index_range rows{
        share.elements.first,
        std::min(share.elements.last, static_cast<std::uint32_t>(pair_list_.rows()))};
    evaluate_pairs<Commit>(rows, out, share.pair_violation, t, step);
    walls_.for_each_set([&](auto& set) { evaluate_walls<Commit>(set, out, share, t, step); });
    if (timed)
      share.contact_seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  [[noreturn]] void report_overlap(const overlap_violation& violation) const {
    const std::string other =
        violation.j == contact_view::wall
            ? std::string("a wall")
            : detail::concat("particle #", numbering_.particle_at(violation.j));
    throw simulation_error(detail::concat(
        "runaway overlap at step ", steps_ + 1, " (t = ", time_, " s): particle #",
        numbering_.particle_at(violation.i), " overlaps ", other, " by ", violation.overlap,
        " m, above the limit ", violation.limit,
        " m (overlap_limit times the smaller radius); the time step is too large or the "
        "contact too soft for the load"));
  }

  template <bool Commit>
  PEBBLE_HOT void evaluate_pairs(index_range rows, load_target out, overlap_violation& violation,
                                 [[maybe_unused]] unsigned lane, detail::load_step step) {
    const auto& x = bodies_.element_positions();
    const auto& r = bodies_.element_radii();
    [[maybe_unused]] const state::drift_motion* drift = nullptr;
    if constexpr (separate_drift) drift = bodies_.drift_motions();
    for (std::uint32_t ei = rows.first; ei < rows.last; ++ei) {
      const std::uint32_t begin = pair_list_.row_begin(ei), end = pair_list_.row_end(ei);
      if (begin == end) continue;
      const std::uint32_t bi = bodies_.body_of(ei);
      const vec3 xi = x[ei], centre_i = bodies_.position[bi];
      const vec3 vi = bodies_.velocity[bi], wi = bodies_.angular_velocity[bi];
      [[maybe_unused]] vec3 drift_vi, drift_wi;
      if constexpr (separate_drift) {
        drift_vi = drift[bi].velocity;
        drift_wi = drift[bi].angular_velocity;
      }
      const double ri = r[ei], inv_mi = bodies_.inverse_mass[bi];
      const double inv_ii = bodies_.rolling_inverse_inertia(bi);
      const pair_entry* pairs_of_i = pairs_.row(bodies_.material[bi]);
      vec3 force_i = vec3::Zero(), torque_i = vec3::Zero();
      for (std::uint32_t slot = begin; slot < end; ++slot) {
        const std::uint32_t ej = pair_list_.neighbor(slot);
        const vec3 d = x[ej] - xi;
        const double reach = ri + r[ej];
        const double distance2 = d.squaredNorm();
        if (distance2 >= reach * reach) {
          if constexpr (Commit) pair_list_.history(slot) = history_type{};
          continue;
        }
        const std::uint32_t bj = bodies_.body_of(ej);
        const double distance = std::sqrt(distance2);
        const double overlap = reach - distance;
        note_overlap(violation, bi, bj, overlap, std::min(ri, r[ej]));
        // 1/distance, R* = r_i r_j / reach and m* = 1 / (1/m_i + 1/m_j) from one division.
        const double mass_sum = inv_mi + bodies_.inverse_mass[bj];
        const double reciprocal = 1 / (distance * reach * mass_sum);
        const vec3 n = d * (reach * mass_sum * reciprocal);
        const auto levers = pair_levers(xi, centre_i, ri, r[ej], overlap, n, bj);
        const vec3& wj = bodies_.angular_velocity[bj];
        detail::contact_frame frame{n,
                                    overlap,
                                    levers.relative_velocity(vi, wi, bodies_.velocity[bj], wj),
                                    vec3{},
                                    ri * r[ej] * distance * mass_sum * reciprocal,
                                    distance * reach * reciprocal,
                                    wi,
                                    wj,
                                    vec3{},
                                    vec3{},
                                    inv_ii + bodies_.rolling_inverse_inertia(bj)};
        if constexpr (separate_drift) {
          const vec3& drift_wj = drift[bj].angular_velocity;
          frame.drift_velocity =
              levers.relative_velocity(drift_vi, drift_wi, drift[bj].velocity, drift_wj);
          frame.drift_angular_velocity_i = drift_wi;
          frame.drift_angular_velocity_j = drift_wj;
        }
        const pair_entry& p = pairs_of_i[bodies_.material[bj]];
        history_type& stored = pair_list_.history(slot);
        [[maybe_unused]] history_type copy;
        if constexpr (!Commit) copy = stored;
        history_type& history = Commit ? stored : copy;
        const detail::contact_loads loads =
            detail::resolve_contact<separate_drift>(contact_, rolling_, frame, p, history, step);
        force_i += loads.force_on_i;
        auto [torque_on_i, taken_from_j] = levers.torques(loads.force_on_i);  // j loses the second
        torque_i += torque_on_i;
        if constexpr (rolling_model::active) {
          torque_i += loads.rolling.on_i;
          taken_from_j -= loads.rolling.on_j;
        }
        out.subtract(bj, loads.force_on_i, taken_from_j);
        if constexpr (has_energy_ledger)
          ledger_.record(lane, {bi, bj, centre_i + levers.arm_i(), n, vec3::Zero(),
                                loads.law.normal, loads.law.normal_elastic, loads.law.tangential,
                                loads.rolling.on_i, loads.rolling.on_j});
      }
      out.force[bi] += force_i;
      out.torque[bi] += torque_i;
    }
  }

  /// Lever arm from a body centre to the contact point x_c = x_e + (r_e - delta/2) n of its
  /// element e. A sphere's element centre is its body centre, so its arm is (r - delta/2) n
  /// exactly; written generally, x_e - X would cost a subtraction that floating point cannot
  /// fold away.
  static vec3 element_arm([[maybe_unused]] const vec3& element, [[maybe_unused]] const vec3& centre,
                          double radius, double overlap, const vec3& n) noexcept {
    if constexpr (shape_type::single_element)
      return (radius - 0.5 * overlap) * n;
    else
      return (element - centre) + (radius - 0.5 * overlap) * n;
  }

  /// The lever arms of a pair contact between element i (at xi, of body centre centre_i) and
  /// an element of body bj (contact_levers.hpp).
  auto pair_levers([[maybe_unused]] const vec3& xi, [[maybe_unused]] const vec3& centre_i,
                   double ri, double rj, double overlap, const vec3& n,
                   [[maybe_unused]] std::uint32_t bj) const noexcept {
    if constexpr (shape_type::single_element) {
      return detail::sphere_levers{n, ri - 0.5 * overlap, rj - 0.5 * overlap};
    } else {
      const vec3 arm_i = element_arm(xi, centre_i, ri, overlap, n);
      return detail::element_levers{arm_i, (centre_i + arm_i) - bodies_.position[bj]};
    }
  }

  template <bool Commit, class Set>
  PEBBLE_HOT void evaluate_walls(Set& set, const load_target& out, work_share& share, unsigned lane,
                                 detail::load_step step) {
    const auto& x = bodies_.element_positions();
    const auto& r = bodies_.element_radii();
    [[maybe_unused]] const state::drift_motion* drift = nullptr;
    if constexpr (separate_drift) drift = bodies_.drift_motions();
    for (std::size_t w = 0; w < set.walls.size(); ++w) {
      const auto& wall = set.walls[w];
      auto& candidates = set.candidates[w];
      const vec3 wall_spin = wall.angular_velocity();
      vec3 wall_force = vec3::Zero();
      const index_range own = candidates.within(share.elements);
      for (std::uint32_t k = own.first; k < own.last; ++k) {
        const std::uint32_t e = candidates.element(k);
        const double overlap = r[e] - wall.signed_distance(x[e]);
        if (overlap <= 0) {
          if constexpr (Commit) candidates.history(k) = history_type{};
          continue;
        }
        const std::uint32_t b = bodies_.body_of(e);
        note_overlap(share.wall_violation, b, contact_view::wall, overlap, r[e]);
        const vec3 n = -wall.normal_at(x[e]);
        const vec3 arm = element_arm(x[e], bodies_.position[b], r[e], overlap, n);
        const vec3 point = bodies_.position[b] + arm;
        const vec3 wall_velocity = wall.velocity_at(point);
        const vec3& wb = bodies_.angular_velocity[b];
        detail::contact_frame frame{n,
                                    overlap,
                                    bodies_.velocity[b] + wb.cross(arm) - wall_velocity,
                                    vec3{},
                                    r[e],
                                    bodies_.mass(b),
                                    wb,
                                    wall_spin,
                                    vec3{},
                                    wall_spin,
                                    bodies_.rolling_inverse_inertia(b)};
        if constexpr (separate_drift) {
          frame.drift_velocity =
              drift[b].velocity + drift[b].angular_velocity.cross(arm) - wall_velocity;
          frame.drift_angular_velocity_i = drift[b].angular_velocity;
        }
        const pair_entry& p = pairs_(bodies_.material[b], set.material[w]);
        history_type& stored = candidates.history(k);
        [[maybe_unused]] history_type copy;
        if constexpr (!Commit) copy = stored;
        history_type& history = Commit ? stored : copy;
        const detail::contact_loads loads =
            detail::resolve_contact<separate_drift>(contact_, rolling_, frame, p, history, step);
        out.force[b] += loads.force_on_i;
        out.torque[b] += arm.cross(loads.force_on_i);
        if constexpr (rolling_model::active) out.torque[b] += loads.rolling.on_i;
        wall_force -= loads.force_on_i;
        if constexpr (has_energy_ledger)
          ledger_.record(lane, {b, detail::contact_record::wall, point, n, wall_velocity,
                                loads.law.normal, loads.law.normal_elastic, loads.law.tangential,
                                loads.rolling.on_i, loads.rolling.on_j});
      }
      set.thread_force[lane * set.walls.size() + w] = wall_force;
    }
  }

  /// Calls f(geometry, coefficients, history, body_i, body_j) for every touching contact at the
  /// current positions and velocities, without changing any history.
  template <class F>
  void visit_touching(F&& f) const {
    if (lists_stale_) return;
    const auto& x = bodies_.element_positions();
    const auto& r = bodies_.element_radii();
    for (std::uint32_t ei = 0; ei < pair_list_.rows(); ++ei)
      for (std::uint32_t slot = pair_list_.row_begin(ei); slot < pair_list_.row_end(ei); ++slot) {
        const std::uint32_t ej = pair_list_.neighbor(slot);
        const vec3 d = x[ej] - x[ei];
        const double overlap = r[ei] + r[ej] - d.norm();
        if (overlap <= 0) continue;
        const std::uint32_t bi = bodies_.body_of(ei), bj = bodies_.body_of(ej);
        const contact::geometry g{d.normalized(),
                                  overlap,
                                  0,
                                  vec3::Zero(),
                                  vec3::Zero(),
                                  r[ei] * r[ej] / (r[ei] + r[ej]),
                                  1 / (bodies_.inverse_mass[bi] + bodies_.inverse_mass[bj])};
        f(g, pairs_(bodies_.material[bi], bodies_.material[bj]), pair_list_.history(slot), bi, bj);
      }
    walls_.for_each_set([&](const auto& set) {
      for (std::size_t w = 0; w < set.walls.size(); ++w)
        for (std::size_t k = 0; k < set.candidates[w].size(); ++k) {
          const std::uint32_t e = set.candidates[w].element(k);
          const double overlap = r[e] - set.walls[w].signed_distance(x[e]);
          if (overlap <= 0) continue;
          const std::uint32_t b = bodies_.body_of(e);
          const contact::geometry g{-set.walls[w].normal_at(x[e]),
                                    overlap,
                                    0,
                                    vec3::Zero(),
                                    vec3::Zero(),
                                    r[e],
                                    bodies_.mass(b)};
          f(g, pairs_(bodies_.material[b], set.material[w]), set.candidates[w].history(k), b,
            contact_view::wall);
        }
    });
  }

  materials materials_;
  contact_law contact_;
  rolling_model rolling_;
  pair_table_type pairs_;
  bodies_type bodies_;
  neighbor::verlet_list<history_type> pair_list_;
  [[no_unique_address]] wall_store walls_;
  [[no_unique_address]] detail::ledger_recorder<has_energy_ledger> ledger_;
  std::vector<vec3> reference_positions_;  // element positions at the last list build
  // Spatial sorting: where each particle is stored, and when the bodies were last sorted.
  detail::particle_numbering numbering_;
  std::uint64_t sort_interval_ = 1000;
  std::optional<std::uint64_t> last_sort_;  ///< the step of the last sort; none yet
  typename bodies_type::advance_report moved_;
  // Threads: the team (none for one thread), what each thread owns, the spills.
  detail::work_split<typename bodies_type::advance_report> work_;
  bool displacement_known_ = false;
  detail::scene_checks checks_;
  std::function<void(const std::string&)> warn_;
  vec3 gravity_ = vec3::Zero();
  double dt_ = 0;
  double skin_ = 0;
  double overlap_limit_ = 0.5;
  double wall_travel_ = 0;
  double time_ = 0;
  double ledger_initial_kinetic_ = 0;
  std::uint64_t steps_ = 0;
  std::uint64_t list_builds_ = 0;
  bool lists_stale_ = true;
  bool loads_stale_ = true;
  bool ledger_stale_ = true;  ///< the ledger restarts at the next step
  bool step_checked_ = false;
};

}  // namespace pebble
