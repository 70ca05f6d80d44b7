// Observers continue from a checkpoint: a run checkpointed, run on past the checkpoint (as a
// program killed later would have) and resumed in a new simulation with new observers writes
// every file byte for byte as the uninterrupted run writes it, and ends with the same
// accumulators: the CSV series (rows written after the checkpoint are dropped), the interval
// averages of a wall's and a mesh's triangles' loads, the numbered snapshot files, a sampling
// grid's windows and the residence times. A series file shorter than the checkpoint says is
// refused naming it.
#include <pebble/insert/regions.hpp>
#include <pebble/io/cell_writer.hpp>
#include <pebble/io/checkpoint.hpp>
#include <pebble/io/contact_writer.hpp>
#include <pebble/io/csv_writer.hpp>
#include <pebble/io/particle_writer.hpp>
#include <pebble/io/series_writer.hpp>
#include <pebble/io/triangle_load_writer.hpp>
#include <pebble/io/wall_load_writer.hpp>
#include <pebble/observe/every.hpp>
#include <pebble/observe/residence.hpp>
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <support/packed_box.hpp>

namespace {

using namespace pebble;
namespace fs = std::filesystem;

using box_config = test::packed_config<shape::sphere>;
using box_simulation = simulation<box_config>;

fs::path fresh_directory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "pebble_observer_resume" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Every file under `dir` by its name, with its bytes.
std::map<std::string, std::string> files_in(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".pebble") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    files[entry.path().filename().string()] = {std::istreambuf_iterator<char>(in), {}};
  }
  return files;
}

double first_height(const box_simulation& s) {
  return s.position(particle_id{0}).z();
}

/// The observers of one run, writing into `dir`, their intervals a few steps of `dt`.
struct box_observers {
  box_observers(const fs::path& dir, double dt)
      : series(dir / "observables.csv"),
        heights(3 * dt, io::series_writer<box_simulation>(dir / "heights.csv",
                                                          {{"first_height", first_height}})),
        floor_load(dir / "floor_load.csv", wall_id<wall::plane>{0}, 10 * dt),
        particles(40 * dt, io::particle_writer(dir / "particles")),
        contacts(70 * dt, io::contact_writer(dir / "contacts")),
        cells(dir / "cells",
              sampling_grid(cartesian_cells{{0, 0, 0}, {0.0456, 0.0456, 0.08}, {2, 2, 3}}),
              60 * dt),
        zone(4 * dt, residence_time(insert::box_region{{0, 0, 0}, {0.0456, 0.0456, 0.02}})) {}

  /// Runs `steps` with every observer.
  void run(box_simulation& sim, int steps) {
    sim.run(steps * sim.time_step(), series, heights, floor_load, particles, contacts, cells, zone);
  }
  void save(const box_simulation& sim, const fs::path& file) {
    io::save_checkpoint(sim, file, series, heights, floor_load, particles, contacts, cells, zone);
  }
  void load(box_simulation& sim, const fs::path& file) {
    io::load_checkpoint(sim, file, series, heights, floor_load, particles, contacts, cells, zone);
  }

  io::csv_writer series;
  periodic<io::series_writer<box_simulation>> heights;
  io::wall_load_writer<wall::plane> floor_load;
  periodic<io::particle_writer> particles;
  periodic<io::contact_writer> contacts;
  io::cell_writer<cartesian_cells> cells;
  periodic<residence_time<insert::box_region>> zone;
};

box_simulation quiet_box(const test::glass_and_wall& m) {
  auto sim = test::packed_box<box_config>(m);
  sim.on_warning([](const std::string&) {});
  return sim;
}

struct mesh_config : defaults {
  using walls = pebble::walls<wall::mesh>;
};

/// Spheres pressed into a floor of two triangles.
simulation<mesh_config> spheres_on_a_mesh(const test::glass_and_wall& m) {
  simulation<mesh_config> sim(m.mats);
  const double a = 0.02, r = 0.002;
  sim.add_wall(wall::mesh({{0, 0, 0}, {a, 0, 0}, {a, a, 0}, {0, a, 0}}, {{0, 1, 2}, {0, 2, 3}}),
               m.steel);
  for (int k = 0; k < 16; ++k)
    sim.add(shape::sphere{r}, m.glass, {(k % 4 + 0.5) * a / 4, (k / 4 + 0.5) * a / 4, r - 2e-6});
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.1 * sim.rayleigh_time_step());
  return sim;
}

}  // namespace

TEST_CASE("every stateful observer continues from a checkpoint as if never interrupted") {
  const test::glass_and_wall m;
  const fs::path whole = fresh_directory("whole"), resumed = fresh_directory("resumed");
  // One run of 433 steps; the resumed run's call before its first step meets the step the
  // checkpoint was taken at again, and every observer ignores it (observe/once_per_step.hpp).
  auto reference = quiet_box(m);
  box_observers all(whole, reference.time_step());
  all.run(reference, 433);

  const fs::path file = resumed / "state.pebble";
  {
    auto interrupted = quiet_box(m);
    box_observers o(resumed, interrupted.time_step());
    o.run(interrupted, 200);
    o.save(interrupted, file);
    o.run(interrupted, 117);  // the rows and files the interrupted run wrote after it
  }
  auto sim = quiet_box(m);
  box_observers o(resumed, sim.time_step());
  o.load(sim, file);
  o.run(sim, 233);

  CHECK(o.cells.files() == all.cells.files());
  CHECK(o.cells.files() == 7);
  const residence_summary expected_zone = all.zone.observer().summary(),
                          got_zone = o.zone.observer().summary();
  CHECK(expected_zone.mean > 0);
  CHECK(got_zone.mean == expected_zone.mean);
  CHECK(got_zone.deviation == expected_zone.deviation);
  const auto expected = files_in(whole), got = files_in(resumed);
  CHECK(expected.size() == got.size());
  CHECK(expected.size() > 20);
  for (const auto& [name, bytes] : expected) {
    CAPTURE(name);
    REQUIRE(got.count(name) == 1);
    CHECK(got.at(name) == bytes);
  }
}

TEST_CASE("a mesh's triangle loads continue from a checkpoint as if never interrupted") {
  const test::glass_and_wall m;
  const fs::path whole = fresh_directory("mesh_whole") / "loads.csv",
                 resumed = fresh_directory("mesh_resumed") / "loads.csv";
  const auto writer = [](const fs::path& file, const simulation<mesh_config>& s) {
    return io::triangle_load_writer(file, wall_id<wall::mesh>{0}, 7 * s.time_step());
  };
  auto reference = spheres_on_a_mesh(m);
  auto all = writer(whole, reference);
  reference.run(300 * reference.time_step(), all);

  const fs::path file = resumed.parent_path() / "state.pebble";
  {
    auto interrupted = spheres_on_a_mesh(m);
    auto w = writer(resumed, interrupted);
    interrupted.run(150 * interrupted.time_step(), w);
    io::save_checkpoint(interrupted, file, w);
    interrupted.run(60 * interrupted.time_step(), w);
  }
  auto sim = spheres_on_a_mesh(m);
  auto w = writer(resumed, sim);
  io::load_checkpoint(sim, file, w);
  sim.run(150 * sim.time_step(), w);
  const auto read = [](const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string rows = read(whole);
  CHECK(std::count(rows.begin(), rows.end(), '\n') > 8);
  CHECK(read(resumed) == read(whole));
}

TEST_CASE("a resumed series refuses a file shorter than its checkpoint says") {
  const test::glass_and_wall m;
  const fs::path dir = fresh_directory("shortened");
  auto sim = quiet_box(m);
  io::csv_writer series(dir / "observables.csv");
  sim.run(5 * sim.time_step(), series);
  io::save_checkpoint(sim, dir / "state.pebble", series);
  fs::resize_file(dir / "observables.csv", 10);
  io::csv_writer again(dir / "observables.csv");
  io::load_checkpoint(sim, dir / "state.pebble", again);
  CHECK_THROWS_WITH_AS(sim.run(sim.time_step(), again),
                       doctest::Contains("observables.csv: the checkpoint's run wrote"),
                       std::runtime_error);
}
