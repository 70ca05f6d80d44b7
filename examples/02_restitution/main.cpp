// Achieved coefficient of restitution against the requested one, for both contact laws and both
// damping rules: a glass bead hits a rigid plane head-on at 1 m/s. The no-attraction clamp ends
// the contact when the damped force reaches zero, before the overlap does; with EDEM's damping
// formula the bead therefore leaves faster than e v, most at small e, while pebble's default
// rule chooses the damping that achieves e (docs/physics/contact.md, "Restitution").
// Writes out/02_restitution/restitution.csv.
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
  const auto rigid = mats.add_rigid();
  mats.pair(glass, glass, {.restitution = e});
  mats.pair(glass, rigid, {.restitution = e});
  pebble::simulation<impact<Contact>> sim{mats, law};
  const double r = 0.005, v = 1.0;
  sim.add(pebble::shape::sphere{r}, glass, {0, 0, r + 1e-7}, {0, 0, -v});
  sim.add_wall(pebble::wall::plane{{0, 0, 0}, {0, 0, 1}}, rigid);
  const double contact_time = sim.hertz_contact_time(v);
  sim.time_step(contact_time / 4000);
  // A fully plastic impact leaves the bead resting on the plane: stop after ten contact times.
  while (sim.position({0}).z() < r + 2e-7 && sim.time() < 10 * contact_time) sim.step();
  return sim.velocity({0}).z() / v;
}

}  // namespace

int main() {
  const std::filesystem::path out = "out/02_restitution";
  std::filesystem::create_directories(out);
  std::ofstream csv(out / "restitution.csv");
  csv << "requested,hertz_mindlin,hookean,hertz_mindlin_edem,hookean_edem\n";
  std::printf("pebble example 02: achieved restitution, glass bead on a rigid plane at 1 m/s\n");
  std::printf("                default rule          EDEM's formula\n");
  std::printf("  requested e   Hertz-M.  Hookean     Hertz-M.  Hookean (k_n = 2e5 N/m)\n");
  constexpr auto edem = pebble::contact::damping_rule::edem_formula;
  for (int k = 0; k <= 10; ++k) {
    const double e = 0.1 * k;
    const double hm = achieved(e, pebble::contact::hertz_mindlin{});
    const double hk = achieved(e, pebble::contact::hookean{.normal_stiffness = 2e5});
    const double hm_edem = achieved(e, pebble::contact::hertz_mindlin{.damping = edem});
    const double hk_edem =
        achieved(e, pebble::contact::hookean{.normal_stiffness = 2e5, .damping = edem});
    std::printf("  %11.2f   %8.4f  %7.4f     %8.4f  %7.4f\n", e, hm, hk, hm_edem, hk_edem);
    csv << e << ',' << hm << ',' << hk << ',' << hm_edem << ',' << hk_edem << '\n';
  }
  std::printf("  wrote %s/restitution.csv\n", out.string().c_str());
}
