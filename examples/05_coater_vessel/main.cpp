// The vessel of a rotary batch seed coater (the SATEC ML2000 of the seed-coater study,
// docs/studies/seed_coater.md, whose vessel header it uses): a stationary cylinder 0.3 m across
// and 0.21 m high, a base turning at 300 rpm and two vertical baffles at 45 deg to the radius,
// 15 mm from the wall. Corn seeds as spheres of
// 7.5 mm +- 3 % (uniform), with the paper's Table 1 and 2 properties (shear modulus already
// reduced a hundredfold there) and constant-torque rolling resistance (Zhou et al.'s model, as
// the paper uses) of 0.1 between seeds and 0.01 against steel. The program reports the base's
// drive torque and the seeds' mean tangential speed, writes them as CSV and the vessel with the
// seeds as a ParaView series, and fails (exit code 1) if a seed has left the vessel.
//
//   example_05_coater_vessel [--particles N] [--time seconds] [--out directory]
//                            [--checkpoint-minutes M] [--resume]
// Ctrl-C writes a checkpoint and ends; --resume continues from it (common/checkpointed_run.hpp).
//
// The baffles' orientation, length and height are not given by the paper; coater_vessel.hpp says
// what is chosen and why. The study itself runs EDEM's standard rolling friction, as the paper
// did; this example keeps the constant torque.
#include <pebble/pebble.hpp>

#include <chrono>
#include <cmath>
#include <coater_vessel.hpp>
#include <common/checkpointed_run.hpp>
#include <common/run_options.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace {

struct coater : pebble::defaults {
  using contact = pebble::contact::hertz_mindlin;
  using rolling = pebble::rolling::constant_torque;
  using walls = pebble::walls<pebble::wall::cylinder, pebble::wall::disc, pebble::wall::rectangle>;
};
using coater_simulation = pebble::simulation<coater>;
using pebble::vec3;

/// The turning base: the vessel's only disc.
constexpr pebble::wall_id<pebble::wall::disc> base{0};

/// The torque the base's drive supplies about the axis [N m]: minus the seeds' torque on it.
double drive_torque(const coater_simulation& s) {
  return -s.wall_torque(base, vec3::Zero()).z();
}

/// The seeds' mean velocity along the base's rotation [m/s].
double mean_tangential_speed(const coater_simulation& s) {
  double tangential = 0;
  for (const pebble::particle_id p : s.particles()) {
    const vec3& x = s.position(p);
    const double rho = std::hypot(x.x(), x.y());
    if (rho > 0) tangential += (x.x() * s.velocity(p).y() - x.y() * s.velocity(p).x()) / rho;
  }
  return tangential / static_cast<double>(s.size());
}

/// The means of both from time `from` on.
struct late_means {
  double from;
  double torque_sum = 0, speed_sum = 0;
  int samples = 0;

  void operator()(const coater_simulation& s) {
    if (s.time() < from) return;
    torque_sum += drive_torque(s);
    speed_sum += mean_tangential_speed(s);
    ++samples;
  }
  template <class Archive>
  void persist(Archive& a) {
    a(torque_sum, speed_sum, samples);
  }
};

}  // namespace

int main(int argc, char** argv) {
  const examples::run_options opt =
      examples::parse_run_options(argc, argv, {1500, 1.0, "out/05_coater_vessel"});
  std::filesystem::create_directories(opt.out);

  pebble::materials mats;
  const auto seed = mats.add({.density = 1163, .shear_modulus = 1e7, .poisson_ratio = 0.25});
  const auto steel = mats.add({.density = 7800, .shear_modulus = 7e10, .poisson_ratio = 0.3});
  mats.pair(seed, seed, {.restitution = 0.6, .friction = 0.3, .rolling_friction = 0.1});
  mats.pair(seed, steel, {.restitution = 0.69, .friction = 0.3, .rolling_friction = 0.01});

  // The vessel of the seed-coater study: its walls and its choices (coater_vessel.hpp).
  const study::coater_vessel vessel;
  const double radius = vessel.radius, height = vessel.height, d = 0.0075;
  coater_simulation sim{mats};
  sim.gravity({0, 0, -9.81});
  vessel.add_walls(sim, steel);

  // Seeds on a jittered lattice above the base, clear of the wall and the baffles.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> size(0.97, 1.03), jitter(-0.05 * d, 0.05 * d);
  const double spacing = 1.15 * d;
  const int across = static_cast<int>(2 * (radius - d) / spacing);
  for (int layer = 0; static_cast<int>(sim.size()) < opt.particles; ++layer) {
    const double z = (layer + 0.7) * spacing;
    if (z > height - d) {
      std::fprintf(stderr, "only %zu of %d seeds fit below the rim\n", sim.size(), opt.particles);
      return 2;
    }
    for (int i = 0; i < across && static_cast<int>(sim.size()) < opt.particles; ++i)
      for (int j = 0; j < across && static_cast<int>(sim.size()) < opt.particles; ++j) {
        const vec3 x(-radius + d + (i + 0.5) * spacing + jitter(rng),
                     -radius + d + (j + 0.5) * spacing + jitter(rng), z);
        bool clear = std::hypot(x.x(), x.y()) < radius - d;
        sim.for_each_wall([&](const auto& w, auto, const vec3&) {
          clear = clear && w.signed_distance(x) > 0.6 * d;
        });
        if (clear) sim.add(pebble::shape::sphere{0.5 * d * size(rng)}, seed, x);
      }
  }
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.skin(0.1 * d);

  auto drive = pebble::every(
      0.005, pebble::io::series_writer<coater_simulation>(
                 opt.out / "drive.csv", {{"drive_torque_Nm", drive_torque},
                                         {"mean_tangential_speed_m_s", mean_tangential_speed}}));
  auto means = pebble::every(0.005, late_means{0.5 * opt.time});
  auto frames = pebble::every(0.05, pebble::io::vtk_writer{opt.out / "vessel"});
  const auto start = std::chrono::steady_clock::now();
  examples::run_checkpointed(sim, opt.checkpoints(), opt.time, drive, means, frames);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  int escaped = 0;
  for (const pebble::particle_id p : sim.particles()) {
    const vec3& x = sim.position(p);
    escaped += std::hypot(x.x(), x.y()) > radius || x.z() < 0;
  }
  std::printf("pebble example 05: %zu corn seeds in a coater vessel, base at 300 rpm, %.2f s\n",
              sim.size(), sim.time());
  const late_means& m = means.observer();
  std::printf("  drive torque (second half, mean)   %.4f N m\n", m.torque_sum / m.samples);
  std::printf("  mean tangential speed              %.3f m/s (base rim %.2f m/s)\n",
              m.speed_sum / m.samples, pebble::wall::rpm(300) * radius);
  std::printf("  seeds outside the vessel           %d\n", escaped);
  std::printf("  wall time %.2f s, %.3g particle-steps/s, %llu steps\n", seconds,
              static_cast<double>(sim.size()) * static_cast<double>(sim.steps()) / seconds,
              static_cast<unsigned long long>(sim.steps()));
  std::printf("  wrote %s/vessel.pvd (ParaView: seeds and walls), drive.csv\n",
              opt.out.string().c_str());
  return escaped == 0 ? 0 : 1;
}
