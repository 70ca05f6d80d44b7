// Fuzzing of the checkpoint reader, built with AddressSanitizer and UndefinedBehaviorSanitizer:
// the checkpoint of a small scene (clumps in a box with a moving floor, after some steps, so
// that histories, candidates and the split are filled) is mutated and loaded. Half the mutants
// get their checksum recomputed, so that the reader's structural checks, not only the checksum,
// are what refuses them. Each input must either load or be refused with invalid_parameter, and
// a refusal must leave the simulation as it was; anything else fails the run.
//
//   fuzz_checkpoint [inputs] [seed]
#include <pebble/clumps.hpp>
#include <pebble/io/checkpoint.hpp>
#include <pebble/pebble.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <fuzz/mutate.hpp>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>

namespace {

using namespace pebble;

struct box : defaults {
  using shape = pebble::shape::clump;
  using rolling = pebble::rolling::constant_torque;
  using walls = pebble::walls<wall::plane>;
};

simulation<box> scene() {
  materials mats;
  const auto glass = mats.add({.density = 2500, .shear_modulus = 8.31e7, .poisson_ratio = 0.3});
  mats.pair(glass, glass, {.restitution = 0.5, .friction = 0.4, .rolling_friction = 0.02});
  simulation<box> sim(mats);
  const shape::clump pair("pair", {{{0, 0, 0}, 0.002}, {{0.002, 0, 0}, 0.0015}});
  for (int k = 0; k < 12; ++k)
    sim.add(pair, glass,
            {0.004 + 0.006 * (k % 3), 0.004 + 0.006 * (k / 3 % 2), 0.004 + 0.005 * (k / 6)},
            Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * k, vec3::UnitZ())));
  const auto floor = sim.add_wall(wall::plane{}, glass);
  sim.add_wall(wall::plane{{0, 0, 0}, {1, 0, 0}}, glass);
  sim.set_wall_motion(floor, {.shift = wall::along(vec3::UnitZ(), wall::sinusoid(1e-4, 0.01))});
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.1 * sim.rayleigh_time_step());
  sim.on_warning([](const std::string&) {});
  return sim;
}

/// Rewrites the payload checksum of a mutant whose header is still whole.
void fix_checksum(std::string& s) {
  const std::size_t magic = 8, version = 4;
  if (s.size() < magic + version + 8) return;
  std::uint64_t length = 0;
  std::memcpy(&length, s.data() + magic + version, 8);
  if (length > s.size()) return;
  const std::size_t sums = magic + version + 8 + static_cast<std::size_t>(length) + 8;
  if (s.size() < sums + 8) return;
  std::uint64_t payload = s.size() - sums - 8;
  std::memcpy(s.data() + sums - 8, &payload, 8);
  const std::uint64_t sum = io::checkpoint_detail::checksum(std::string_view(s).substr(sums + 8));
  std::memcpy(s.data() + sums, &sum, 8);
}

void no_edit(std::string&, std::mt19937_64&) {}

}  // namespace

int main(int argc, char** argv) {
  const long inputs = argc > 1 ? std::atol(argv[1]) : 2000;
  std::mt19937_64 rng(argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1);
  auto original = scene();
  original.run(200 * original.time_step());
  const auto file = std::filesystem::temp_directory_path() / "pebble_fuzz_checkpoint.pebble";
  io::save_checkpoint(original, file);
  std::string valid;
  {
    std::ifstream in(file, std::ios::binary);
    valid.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto target = scene();
  return fuzz::drive(
      "fuzz_checkpoint", inputs,
      [&](long i) {
        std::string input = fuzz::mutate(valid, rng, no_edit);
        if (i % 2) fix_checksum(input);
        return input;
      },
      [&](const std::string& input) {
        auto sim = target;
        try {
          io::load_checkpoint_bytes(sim, input, "fuzz input");
        } catch (const invalid_parameter&) {
          if (sim.steps() != target.steps() || sim.time() != target.time())
            throw std::logic_error("a refused checkpoint changed the simulation");
          throw;
        }
      });
}
