// expect: pebble::particle_id
// A storage slot (or any integer) is not a particle: accessors take the handle add() returned.
#include <pebble/pebble.hpp>
int main() {
  pebble::simulation<pebble::defaults> sim{pebble::materials{}};
  const std::uint32_t slot = 0;
  (void)sim.position(slot);
}
