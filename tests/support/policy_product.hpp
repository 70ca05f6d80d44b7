#pragma once
// The cartesian product of the policy families, as a std::tuple of bundles for doctest's
// TEST_CASE_TEMPLATE_APPLY. The rolling models are those of pebble/rolling/models.hpp; adding an
// integrator here adds it to every product test; contact laws are listed in tests/CMakeLists.txt,
// one translation unit each.
#include <pebble/pebble.hpp>

#include <boost/hana/cartesian_product.hpp>
#include <boost/hana/fuse.hpp>
#include <boost/hana/transform.hpp>
#include <boost/hana/tuple.hpp>
#include <boost/hana/type.hpp>
#include <boost/hana/unpack.hpp>

#include <support/bundle.hpp>
#include <tuple>

namespace pebble::test {

namespace hana = boost::hana;

/// Every model of the family list (rolling/models.hpp).
template <class... Models>
constexpr auto tuple_of(std::tuple<Models...>*) {
  return hana::tuple_t<Models...>;
}
inline constexpr auto rolling_models = tuple_of(static_cast<rolling::models*>(nullptr));
inline constexpr auto integrators =
    hana::tuple_t<integrate::velocity_verlet, integrate::symplectic_euler>;

template <bool Ledger, class Contacts>
constexpr auto product_over(Contacts contacts) {
  const auto triples =
      hana::cartesian_product(hana::make_tuple(contacts, rolling_models, integrators));
  const auto bundles = hana::transform(
      triples, hana::fuse([](auto c, auto r, auto i) {
        return hana::type_c<bundle<typename decltype(c)::type, typename decltype(r)::type,
                                   typename decltype(i)::type, Ledger>>;
      }));
  return hana::unpack(bundles, hana::template_<std::tuple>);
}

/// contact x rolling x integrator for one contact law (TUs split by law to bound compile time).
template <class Contact, bool Ledger = false>
using product_for = typename decltype(product_over<Ledger>(hana::tuple_t<Contact>))::type;

/// rolling x integrator with Hertz-Mindlin for one clump shape.
template <class Shape, bool Ledger>
constexpr auto shaped_product() {
  const auto pairs = hana::cartesian_product(hana::make_tuple(rolling_models, integrators));
  const auto bundles = hana::transform(
      pairs, hana::fuse([](auto r, auto i) {
        return hana::type_c<bundle<contact::hertz_mindlin, typename decltype(r)::type,
                                   typename decltype(i)::type, Ledger, Shape>>;
      }));
  return hana::unpack(bundles, hana::template_<std::tuple>);
}
template <class Shape, bool Ledger = true>
using product_for_shape = typename decltype(shaped_product<Shape, Ledger>())::type;

/// A contact law configured for tests: Hookean needs a stiffness source.
template <class Contact>
Contact test_law() {
  if constexpr (std::is_same_v<Contact, contact::hookean>)
    return contact::hookean{.design_speed = 1.0};
  else
    return Contact{};
}

}  // namespace pebble::test
