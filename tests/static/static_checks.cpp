// What a bundle does not name is absent: compile-time checks of sizes and traits. Each check is a
// static_assert, so this file failing to compile is the failure; the test case records that it
// was built.
#include <pebble/contact/concept.hpp>
#include <pebble/detail/wall_store.hpp>
#include <pebble/integrate/concept.hpp>
#include <pebble/clumps.hpp>
#include <pebble/rolling/concept.hpp>
#include <pebble/wall/concept.hpp>

#include <doctest/doctest.h>

#include <type_traits>

namespace {

using namespace pebble;

struct no_walls : defaults {};
struct plane_walls : defaults {
  using walls = pebble::walls<wall::plane>;
};
struct with_ledger : defaults {
  static constexpr bool energy_ledger = true;
};
struct symplectic : defaults {
  using integrator = ::pebble::integrate::symplectic_euler;
};

// rolling::none adds no bytes to a contact's history.
using hm_none = contact_history<contact::hertz_mindlin, rolling::none>;
static_assert(sizeof(hm_none) == sizeof(contact::tangential_spring));
static_assert(sizeof(contact_history<contact::hookean, rolling::none>) ==
              sizeof(contact::hookean::history_type));
static_assert(sizeof(contact::hookean::history_type) ==
              4 * sizeof(double));  // spring and cached k_n
static_assert(std::is_empty_v<rolling::none::history_type>);
// The present models keep no rolling state either; a model that does would add exactly its own.
static_assert(sizeof(contact_history<contact::hertz_mindlin, rolling::constant_torque>) ==
              sizeof(hm_none));

// A bundle without walls has no wall storage: an empty tuple, folded into no bytes.
static_assert(std::is_empty_v<detail::wall_store<hm_none, walls<>>>);
static_assert(!std::is_empty_v<detail::wall_store<hm_none, walls<wall::plane>>>);
static_assert(sizeof(simulation<no_walls>) < sizeof(simulation<plane_walls>));
static_assert(!detail::wall_store<hm_none, walls<>>::lists<wall::plane>);

// Without the ledger there is no recorder state; with it there is.
static_assert(std::is_empty_v<detail::ledger_recorder<false>>);
static_assert(sizeof(simulation<no_walls>) < sizeof(simulation<with_ledger>));
template <class S>
concept reports_ledger = requires(const S& s) {
  s.ledger();
};
static_assert(!reports_ledger<simulation<no_walls>>);
static_assert(reports_ledger<simulation<with_ledger>>);

// Spheres: no orientation, no element indirection, scalar inertia; integrators that do not
// correct with the previous loads do not store them.
static_assert(std::is_empty_v<state::previous_loads<false>>);
static_assert(sizeof(state::sphere_bodies<false>) < sizeof(state::sphere_bodies<true>));
static_assert(sizeof(simulation<symplectic>) < sizeof(simulation<no_walls>));
static_assert(
    std::is_same_v<decltype(state::sphere_bodies<false>::inverse_inertia), std::vector<double>>);
static_assert(state::sphere_bodies<false>::body_of(17) == 17);
static_assert(shape::sphere::single_element);

// An axisymmetric clump carries an axis, not a quaternion, and a two-number inverse inertia; a
// general clump a quaternion; a sphere nothing.
using axial_store =
    state::body_store<shape::axisymmetric_clump, integrate::rotation::splitting, true>;
using general_store = state::body_store<shape::clump, integrate::rotation::splitting, true>;
static_assert(std::is_same_v<axial_store::orientation_type, vec3>);
static_assert(sizeof(axial_store::inverse_inertia_type) == 2 * sizeof(double));
static_assert(std::is_same_v<general_store::orientation_type, Eigen::Quaterniond>);
static_assert(!state::sphere_bodies<true>::has_orientation && axial_store::has_orientation);
static_assert(integrate::rotation::DriftsAxis<integrate::rotation::splitting> &&
              integrate::rotation::DriftsQuaternion<integrate::rotation::splitting>);
static_assert(!integrate::rotation::DriftsAxis<integrate::rotation::explicit_quaternion>);

// Every shipped model satisfies its family's concept; something else does not.
static_assert(contact::ContactLaw<contact::hookean> && contact::ContactLaw<contact::hertz_mindlin>);
static_assert(rolling::RollingModel<rolling::none> &&
              rolling::RollingModel<rolling::constant_torque> &&
              rolling::RollingModel<rolling::rvd> && rolling::RollingModel<rolling::viscous>);
static_assert(integrate::Integrator<integrate::velocity_verlet> &&
              integrate::Integrator<integrate::symplectic_euler>);
static_assert(wall::Wall<wall::plane>);
static_assert(!contact::ContactLaw<rolling::rvd> && !rolling::RollingModel<contact::hookean>);
static_assert(!integrate::Integrator<wall::plane> && !wall::Wall<integrate::symplectic_euler>);
static_assert(integrate::velocity_verlet::order == 2 && integrate::symplectic_euler::order == 1);

}  // namespace

TEST_CASE("compile-time checks hold (this file compiled)") {
  CHECK(true);
}
