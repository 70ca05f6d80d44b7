#pragma once
// What an integrator must provide. It is a stepper in the sense of Boost.Odeint: a stated order
// and a step(system, dt) written with the system's primitive moves:
//   kick(h)            v += h a (loads of the last evaluation), recorded by the energy ledger
//   drift(h)           x += h v, walls follow their prescribed motion
//   predict(h)         like kick, but to be corrected after the next evaluation (not recorded)
//   advance(a, d, p)   kick(a), drift(d), predict(p) fused into one pass over the bodies
//   evaluate_loads(h)  neighbour check, contact loads at the current state; the contact
//                      histories advance by h, the time since the previous evaluation (the
//                      springs by the sliding of the last drift)
//   correct(h)         turns the last predict(h) into a kick with the new loads (recorded)
// predict and correct exist only when keeps_previous_loads is true.
#include <concepts>
#include <string_view>

namespace pebble::integrate {

/// Stands in for a system when an integrator is checked: every move, doing nothing.
struct archetype_system {
  void kick(double) {}
  void drift(double) {}
  void predict(double) {}
  void advance(double, double, double) {}
  void evaluate_loads(double) {}
  void correct(double) {}
};

template <class T>
concept Integrator = requires(archetype_system& s, double dt) {
  { T::order } -> std::convertible_to<int>;
  { T::keeps_previous_loads } -> std::convertible_to<bool>;
  { T::name } -> std::convertible_to<std::string_view>;
  T::step(s, dt);
};

template <class T>
constexpr bool check_integrator() {
  static_assert(
      requires {
        { T::order } -> std::convertible_to<int>;
      },
      "an integrator needs static constexpr int order (its order of accuracy)");
  static_assert(
      requires {
        { T::keeps_previous_loads } -> std::convertible_to<bool>;
      },
      "an integrator needs static constexpr bool keeps_previous_loads");
  static_assert(
      requires {
        { T::name } -> std::convertible_to<std::string_view>;
      },
      "an integrator needs static constexpr std::string_view name");
  static_assert(
      requires(archetype_system & s, double dt) { T::step(s, dt); },
      "an integrator needs template <class System> static void step(System&, double dt)");
  return true;
}

}  // namespace pebble::integrate
