// Achieved coefficient of restitution against the input one, for both contact laws: a glass bead
// hits a rigid plane head-on at 1 m/s. The no-attraction clamp ends the contact when the damped
// force reaches zero, before the overlap does, so the bead leaves faster than e v: the achieved
// value is above the input, most at small e. Writes out/02_restitution/restitution.csv.
#include <pebble/pebble.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace {

template <class Contact>
struct impact : pebble::defaults {
  using contact = Contact;
  using walls = pebble::walls<pebble::wall::plane>;
};

template <class Contact>
double achieved(double e, Contact law) {
  pebble::materials mats;
  const auto glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  const auto rigid =
      mats.add_rigid();
  mats.pair(glass, glass, {.restitution = e});
  mats.pair(glass, rigid, {.restitution = e});
  pebble::simulation<impact<Contact>> sim{mats, law};
  const double r = 0.005, v = 1.0;
  sim.add(pebble::shape::sphere{r}, glass, {0, 0, r + 1e-7}, {0, 0, -v});
  sim.add_wall(pebble::wall::plane{{0, 0, 0}, {0, 0, 1}}, rigid);
  sim.time_step(sim.hertz_contact_time(v) / 4000);
  while (sim.position(0).z() < r + 2e-7) sim.step();
  return sim.velocity(0).z() / v;
}

}  // namespace

int main() {
  const std::filesystem::path out = "out/02_restitution";
  std::filesystem::create_directories(out);
  std::ofstream csv(out / "restitution.csv");
  csv << "input,hertz_mindlin,hookean\n";
  std::printf("pebble example 02: achieved restitution, glass bead on a rigid plane at 1 m/s\n");
  std::printf("  input e   Hertz-Mindlin   Hookean (k_n = 2e5 N/m)\n");
  for (int k = 1; k <= 10; ++k) {
    const double e = 0.1 * k;
    const double hm = achieved(e, pebble::contact::hertz_mindlin{});
    const double hk = achieved(e, pebble::contact::hookean{.normal_stiffness = 2e5});
    std::printf("  %7.2f   %13.4f   %7.4f\n", e, hm, hk);
    csv << e << ',' << hm << ',' << hk << '\n';
  }
  std::printf("  wrote %s/restitution.csv\n", out.string().c_str());
}
