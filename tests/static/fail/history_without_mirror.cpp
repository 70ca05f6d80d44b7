// expect: a rolling model's history_type needs void mirror() noexcept
#include <pebble/pebble.hpp>
struct one_sided {
  pebble::vec3 angle = pebble::vec3::Zero();  // a direction, but no way to change sides
};
struct broken_model {
  using history_type = one_sided;
  static constexpr bool active = false;
  static constexpr std::string_view name = "broken";
  void validate() const {}
};
struct cfg : pebble::defaults {
  using rolling = broken_model;
};
int main() {
  pebble::simulation<cfg> sim{pebble::materials{}};
}
