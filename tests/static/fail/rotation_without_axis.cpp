// expect: this rotation scheme cannot turn the axis of an axisymmetric clump
#include <pebble/clumps.hpp>
struct cfg : pebble::defaults {
  using shape = pebble::shape::axisymmetric_clump;
  using rotation = pebble::integrate::rotation::explicit_quaternion;
};
int main() {
  pebble::simulation<cfg> sim{pebble::materials{}};
}
