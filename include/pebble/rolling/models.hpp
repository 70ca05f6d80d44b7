#pragma once
// The rolling models pebble ships, as headers and as a type list: the test suites run every
// model of the list with every contact law and integrator (tests/support/policy_product.hpp).
// A new model is its header, included here, and its name in the list.
#include <pebble/rolling/constant_torque.hpp>
#include <pebble/rolling/edem_standard.hpp>
#include <pebble/rolling/none.hpp>
#include <pebble/rolling/rvd.hpp>
#include <pebble/rolling/viscous.hpp>

#include <tuple>

namespace pebble::rolling {

using models = std::tuple<none, constant_torque, rvd, edem_standard, viscous>;

}  // namespace pebble::rolling
