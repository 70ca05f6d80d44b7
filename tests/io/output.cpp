// VTK and CSV output: the files a run writes parse back to the simulation's state.
#include <pebble/pebble.hpp>

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <support/approx.hpp>
#include <support/scenes.hpp>
#include <support/vtk_read.hpp>
#include <vector>

namespace {

using namespace pebble;

using ledger_config =
    test::bundle<contact::hertz_mindlin, rolling::none, integrate::velocity_verlet, true>;

using test::data_array;
using test::slurp;

}  // namespace

TEST_CASE("vtk_writer writes one .vtp per frame and a .pvd collection ParaView can open") {
  const auto dir = std::filesystem::temp_directory_path() / "pebble_test_output";
  std::filesystem::remove_all(dir);
  test::glass_and_wall m;
  simulation<ledger_config> sim(m.mats);
  for (int i = 0; i < 5; ++i)
    sim.add(shape::sphere{0.004 + 0.0002 * i}, m.glass, {0.01 * i, 0, 0.02}, {0, 0, -0.5},
            {1.0 * i, 0, 0});
  sim.add_wall(wall::plane{{0, 0, 0}, {0, 0, 1}}, m.steel);
  sim.gravity({0, 0, -9.81});
  sim.time_step(0.2 * sim.rayleigh_time_step());
  sim.run(0.05, every(0.01, io::vtk_writer{dir / "drop"}),
          every(0.005, io::csv_writer{dir / "drop.csv"}));

  const std::string pvd = slurp(dir / "drop.pvd");
  const std::regex dataset(
      "<DataSet timestep=\"([0-9.e+-]+)\" part=\"0\" file=\"(drop_[0-9]{6}\\.vtp)\"/>");
  std::vector<std::string> files;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), dataset);
       it != std::sregex_iterator(); ++it)
    files.push_back((*it)[2]);
  REQUIRE(files.size() == 6);  // t = 0, 0.01, ..., 0.05
  for (const auto& f : files) CHECK(std::filesystem::exists(dir / f));

  // The last frame holds the final state.
  const std::string last = slurp(dir / files.back());
  CHECK(last.find("<Piece NumberOfPoints=\"5\" NumberOfVerts=\"5\">") != std::string::npos);
  const auto x = data_array(last, "position"), r = data_array(last, "radius"),
             v = data_array(last, "velocity"), w = data_array(last, "angular_velocity"),
             f = data_array(last, "force");
  REQUIRE(x.size() == 15);
  REQUIRE(r.size() == 5);
  for (std::uint32_t i = 0; i < 5; ++i) {
    for (int k = 0; k < 3; ++k) {
      CHECK(x[3 * i + k] == doctest::Approx(sim.position({i})[k]).epsilon(1e-9));
      CHECK(v[3 * i + k] == doctest::Approx(sim.velocity({i})[k]).epsilon(1e-9));
      CHECK(w[3 * i + k] == doctest::Approx(sim.angular_velocity({i})[k]).epsilon(1e-9));
      CHECK(f[3 * i + k] == doctest::Approx(sim.force({i})[k]).epsilon(1e-9));
    }
    CHECK(r[i] == doctest::Approx(sim.radius({i})));
  }

  // CSV: a header and one row per 5 ms, every row as wide as the header.
  std::ifstream csv(dir / "drop.csv");
  std::string header, row;
  std::getline(csv, header);
  CHECK(header.rfind("time,kinetic_translational,kinetic_rotational", 0) == 0);
  CHECK(header.find("normal_damping") != std::string::npos);
  const auto columns = [](const std::string& s) { return std::count(s.begin(), s.end(), ',') + 1; };
  std::vector<std::string> rows;
  while (std::getline(csv, row)) rows.push_back(row);
  REQUIRE(rows.size() == 11);
  for (const auto& line : rows) CHECK(columns(line) == columns(header));
  const observables o = observe(sim);
  double t = 0, kinetic = 0;
  char comma;
  std::istringstream(rows.back()) >> t >> comma >> kinetic;
  CHECK(t == doctest::Approx(sim.time()));
  CHECK(kinetic == pebble::test::relative(o.kinetic_translational, 1e-9));
  std::filesystem::remove_all(dir);
}

TEST_CASE("observables: momenta and energies of a known state") {
  test::glass_and_wall m;
  simulation<ledger_config> sim(m.mats);
  sim.add(shape::sphere{0.005}, m.glass, {1, 0, 0}, {0, 2, 0}, {0, 0, 3});
  sim.add(shape::sphere{0.005}, m.glass, {0, 1, 0}, {-1, 0, 0});
  sim.time_step(1e-6);
  sim.update_loads();
  const observables o = observe(sim);
  const double mass = sim.mass({0}), inertia = sim.moment_of_inertia({0});
  CHECK(mass == pebble::test::relative(2500 * 4.0 / 3.0 * M_PI * 1.25e-7, 1e-9));
  CHECK(inertia == pebble::test::relative(0.4 * mass * 2.5e-5, 1e-9));
  CHECK(o.kinetic_translational == pebble::test::relative(0.5 * mass * 4 + 0.5 * mass * 1, 1e-9));
  CHECK(o.kinetic_rotational == pebble::test::relative(0.5 * inertia * 9, 1e-9));
  CHECK((o.linear_momentum - vec3(-mass, 2 * mass, 0)).norm() < 1e-15);
  // L = x0 cross m v0 + x1 cross m v1 + I w0 = (0, 0, 2m) + (0, 0, m) + (0, 0, 3 I).
  CHECK(o.angular_momentum.z() == pebble::test::relative(3 * mass + 3 * inertia, 1e-9));
  CHECK(o.particle_contacts == 0);
}
