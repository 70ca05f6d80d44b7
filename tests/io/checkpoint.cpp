// Checkpoints: a run continued from a checkpoint is bit for bit the uninterrupted run, for every
// shape, on one and two threads, with moving and servo-driven walls, the energy ledger and an
// insertion stream; a file of another bundle, truncated, corrupted or of another scene is
// refused with a message naming the difference and leaves the simulation as it was; the
// periodic observer keeps the newest files.
#include <pebble/insert/regions.hpp>
#include <pebble/insert/size_distribution.hpp>
#include <pebble/insert/stream.hpp>
#include <pebble/io/checkpoints.hpp>

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <support/digest.hpp>
#include <support/errors.hpp>
#include <support/packed_box.hpp>

namespace {

using namespace pebble;

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "pebble_checkpoint_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

/// The packed box with its floor shaken and one side wall servo-driven against the bodies.
template <class Cfg>
simulation<Cfg> moving_box(const test::glass_and_wall& m) {
  auto sim = test::packed_box<Cfg>(m);
  sim.on_warning([](const std::string&) {});
  sim.set_wall_motion(wall_id<wall::plane>{0},
                      {.shift = wall::along(vec3::UnitZ(), wall::sinusoid(2e-4, 0.002))});
  sim.set_wall_servo(
      wall_id<wall::plane>{2},
      {.direction = -vec3::UnitX(), .target_force = 2, .gain = 1e-3, .max_speed = 0.05});
  return sim;
}

/// Runs `steps`, checkpoints, runs `more`; then a simulation set up alike loads the checkpoint
/// and runs `more`: both end in the same state, bit for bit.
template <class Make>
void check_continuation(Make&& make, unsigned threads, int steps, int more) {
  auto original = make();
  original.threads(threads);
  original.run(steps * original.time_step());
  const auto file = scratch("continued.pebble");
  io::save_checkpoint(original, file);
  original.run(more * original.time_step());

  auto resumed = make();
  resumed.threads(threads);
  io::load_checkpoint(resumed, file);
  CHECK(resumed.steps() == static_cast<std::uint64_t>(steps));
  resumed.run(more * resumed.time_step());
  CHECK(test::state_digest(resumed) == test::state_digest(original));
  CHECK(resumed.list_builds() == original.list_builds());
  CHECK(resumed.wall_force(wall_id<wall::plane>{2}) ==
        original.wall_force(wall_id<wall::plane>{2}));
}

}  // namespace

TEST_CASE_TEMPLATE("a run continued from a checkpoint is the uninterrupted run, bit for bit", Shape,
                   shape::sphere, shape::axisymmetric_clump, shape::clump) {
  const test::glass_and_wall m;
  auto make = [&] { return moving_box<test::packed_config<Shape>>(m); };
  SUBCASE("one thread") {
    check_continuation(make, 1, 150, 250);
  }
  SUBCASE("two threads") {
    check_continuation(make, 2, 150, 250);
  }
}

TEST_CASE("the energy ledger continues from a checkpoint") {
  const test::glass_and_wall m;
  using Cfg = test::packed_config<shape::clump, integrate::velocity_verlet, true>;
  auto original = moving_box<Cfg>(m);
  original.run(100 * original.time_step());
  const auto file = scratch("ledger.pebble");
  io::save_checkpoint(original, file);
  original.run(100 * original.time_step());
  auto resumed = moving_box<Cfg>(m);
  io::load_checkpoint(resumed, file);
  resumed.run(100 * resumed.time_step());
  const energy_ledger& a = original.ledger();
  const energy_ledger& b = resumed.ledger();
  CHECK(a.normal_damping > 0);
  CHECK(b.gravity_work == a.gravity_work);
  CHECK(b.wall_work == a.wall_work);
  CHECK(b.normal_damping == a.normal_damping);
  CHECK(b.normal_elastic_work == a.normal_elastic_work);
  CHECK(resumed.ledger_initial_kinetic_energy() == original.ledger_initial_kinetic_energy());
}

TEST_CASE("an insertion stream continues from a checkpoint with its random state") {
  const test::glass_and_wall m;
  using Cfg = test::packed_config<shape::sphere>;
  auto make = [&] {
    simulation<Cfg> sim(m.mats);
    sim.add_wall(wall::plane{vec3::Zero(), vec3::UnitZ()}, m.steel);
    sim.gravity({0, 0, -9.81});
    sim.time_step(2e-6);
    sim.on_warning([](const std::string&) {});
    return sim;
  };
  auto make_inlet = [&] {
    return insert::stream(insert::box_region{{0, 0, 0.05}, {0.05, 0.05, 0.08}},
                          insert::size_distribution::uniform(0.003, 0.005), m.glass,
                          insert::stream_rate::count(20000), 11, vec3(0, 0, -0.5),
                          {.interval = 50});
  };
  auto original = make();
  auto inlet = make_inlet();
  original.run(300 * original.time_step(), inlet);
  const auto file = scratch("stream.pebble");
  io::save_checkpoint(original, file, inlet);
  original.run(300 * original.time_step(), inlet);

  auto resumed = make();
  auto resumed_inlet = make_inlet();
  io::load_checkpoint(resumed, file, resumed_inlet);
  resumed.run(300 * resumed.time_step(), resumed_inlet);
  REQUIRE(original.size() > 5);
  CHECK(resumed.size() == original.size());
  CHECK(resumed_inlet.inserted().particles == inlet.inserted().particles);
  CHECK(test::state_digest(resumed) == test::state_digest(original));
}

TEST_CASE("a checkpoint that does not fit is refused and changes nothing") {
  const test::glass_and_wall m;
  using Cfg = test::packed_config<shape::sphere>;
  auto sim = test::packed_box<Cfg>(m);
  sim.on_warning([](const std::string&) {});
  sim.run(20 * sim.time_step());
  const auto file = scratch("refused.pebble");
  io::save_checkpoint(sim, file);
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  auto write = [&](const std::string& name, const std::string& content) {
    const auto path = scratch(name);
    std::ofstream(path, std::ios::binary) << content;
    return path;
  };
  auto target = test::packed_box<Cfg>(m);
  const std::uint64_t before = test::state_digest(target);
  auto refusal = [&](const std::filesystem::path& path) {
    const std::string message = test::message_of([&] { io::load_checkpoint(target, path); });
    CHECK(test::state_digest(target) == before);
    CHECK(target.steps() == 0);
    return message;
  };

  SUBCASE("another bundle") {
    using other = test::bundle<contact::hertz_mindlin, rolling::none, integrate::velocity_verlet,
                               false, shape::sphere>;
    simulation<other> foreign(m.mats);
    const std::string message = test::message_of([&] { io::load_checkpoint(foreign, file); });
    CHECK(test::contains(message, "rolling=constant_torque"));
    CHECK(test::contains(message, "this one has rolling=none"));
  }
  SUBCASE("truncated") {
    CHECK(test::contains(refusal(write("cut.pebble", bytes.substr(0, bytes.size() - 7))),
                         "truncated"));
    CHECK(test::contains(refusal(write("header.pebble", bytes.substr(0, 12))), "ends within"));
  }
  SUBCASE("corrupted") {
    std::string damaged = bytes;
    damaged[damaged.size() / 2] ^= 0x10;
    CHECK(test::contains(refusal(write("damaged.pebble", damaged)), "checksum does not match"));
  }
  SUBCASE("not a checkpoint, or missing") {
    CHECK(
        test::contains(refusal(write("text.pebble", "x,y,z\n1,2,3\n")), "not a pebble checkpoint"));
    CHECK(test::contains(refusal(scratch("absent.pebble")), "cannot be opened"));
  }
  SUBCASE("another format version") {
    std::string later = bytes;
    later[8] = 9;
    CHECK(test::contains(refusal(write("later.pebble", later)), "format version 9"));
  }
  SUBCASE("other walls") {
    simulation<Cfg> fewer(m.mats);
    fewer.add_wall(wall::plane{vec3::Zero(), vec3::UnitZ()}, m.steel);
    const std::string message = test::message_of([&] { io::load_checkpoint(fewer, file); });
    CHECK(test::contains(message, "it holds 5 walls of kind plane, the simulation 1"));
    auto moving = test::packed_box<Cfg>(m);
    moving.set_wall_motion(wall_id<wall::plane>{0},
                           {.shift = wall::along(vec3::UnitZ(), wall::steady(0.1))});
    CHECK(test::contains(test::message_of([&] { io::load_checkpoint(moving, file); }),
                         "set the same motion before loading"));
  }
  SUBCASE("other observers") {
    auto marker = at(1.0, [](const auto&) {});
    CHECK(test::contains(test::message_of([&] { io::load_checkpoint(target, file, marker); }),
                         "it holds the states of 0 observers; 1 were given"));
  }
}

TEST_CASE("a crash during a write leaves the previous checkpoint whole") {
  const test::glass_and_wall m;
  using Cfg = test::packed_config<shape::sphere>;
  auto sim = test::packed_box<Cfg>(m);
  sim.on_warning([](const std::string&) {});
  const auto file = scratch("atomic.pebble");
  io::save_checkpoint(sim, file);
  auto partial = file;
  partial += ".partial";
  CHECK(!std::filesystem::exists(partial));  // written there, then renamed
  std::ofstream(partial, std::ios::binary) << "PEBBLECK half a file";  // a write cut short
  auto target = test::packed_box<Cfg>(m);
  io::load_checkpoint(target, file);
  CHECK(test::state_digest(target) == test::state_digest(sim));
  std::filesystem::remove(partial);
}

TEST_CASE("periodic checkpoints keep the newest files and a run resumes from the latest") {
  const test::glass_and_wall m;
  using Cfg = test::packed_config<shape::sphere>;
  const auto prefix = scratch("series/pour");
  std::filesystem::remove_all(prefix.parent_path());
  auto original = test::packed_box<Cfg>(m);
  original.on_warning([](const std::string&) {});
  io::checkpoints saver(prefix, {.every_steps = 50, .keep = 2});
  original.run(220 * original.time_step(), saver);
  CHECK(saver.written() == 4);
  const auto latest = io::latest_checkpoint(prefix);
  CHECK(latest == saver.latest());
  CHECK(latest.filename() == "pour.000000000200.pebble");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& f : std::filesystem::directory_iterator(prefix.parent_path()))
    ++files;
  CHECK(files == 2);
  original.run(30 * original.time_step());

  auto resumed = test::packed_box<Cfg>(m);
  io::load_checkpoint(resumed, latest);
  resumed.run(50 * resumed.time_step());
  CHECK(test::state_digest(resumed) == test::state_digest(original));

  CHECK(test::contains(test::message_of([&] { io::checkpoints(prefix, {}); }), "never write"));
  CHECK(test::contains(
      test::message_of([&] { io::checkpoints(prefix, {.every_steps = 1, .keep = 0}); }),
      "keep = 0"));
}
